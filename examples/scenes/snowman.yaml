# A snowman on a tiled floor under a soft sun and a blue sky: the features an artist expects
# around a blobby model (ground, a sky that lights it, a sun with soft shadows, sRGB colours,
# auto framing). `blobtex render examples/scenes/snowman.yaml`
camera: {auto: true, fov: 32}
image: {width: 640, height: 480, spp: 16}
sky: {zenith: [0.32, 0.52, 0.85], horizon: [0.86, 0.91, 0.98], strength: 0.6}
ground: {height: 0, texture: {name: tiles, scale: [0.5, 0.5]}}
textures:
  tiles: {procedural: checker, cells: [2, 2], colors: [[0.82, 0.8, 0.76], [0.62, 0.6, 0.57]]}
lights:
  - {type: sun, direction: [-0.6, -1, -0.5], angle: 5, intensity: 0.95, color: [1, 0.96, 0.88]}
model:
  union:
    # strength 3 puts each ball's surface at 0.73 R instead of R/2, so the balls keep their
    # shape and blend only at short necks.
    - blend:
        - point: {name: bottom, center: [0, 1.1, 0], radius: 1.64, strength: 3, color: "#f2f3f7", specular: 0.1}
        - point: {name: middle, center: [0, 2.95, 0], radius: 1.23, strength: 3, color: "#f2f3f7", specular: 0.1}
        - point: {name: head, center: [0, 4.3, 0], radius: 0.89, strength: 3, color: "#f2f3f7", specular: 0.1}
    # In a union, not the blend, so that the small features keep their own colours (eq. 3
    # would weigh them against the much larger balls).
    - blend:
        - cone: {name: nose, from: [0, 4.3, 0.45], to: [0, 4.26, 1.1], radius_from: 0.3, radius_to: 0.1, color: "#f07818"}
        - point: {name: eye-l, center: [-0.22, 4.45, 0.56], radius: 0.2, color: "#202020"}
        - point: {name: eye-r, center: [0.22, 4.45, 0.56], radius: 0.2, color: "#202020"}
        - point: {name: button-1, center: [0, 3.15, 0.86], radius: 0.24, color: "#202020"}
        - point: {name: button-2, center: [0, 2.7, 0.88], radius: 0.24, color: "#202020"}
