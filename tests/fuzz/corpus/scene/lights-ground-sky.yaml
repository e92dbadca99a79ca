camera: {auto: true, fov: 30}
image: {width: 8, height: 6, spp: 2}
sky: {zenith: "#4060c0", horizon: {linear: [0.8, 0.85, 0.9]}, strength: 0.5}
ground: {height: -1, texture: {name: c, scale: [0.5, 2], rotate: 30, mirror_u: true}, reflection: 0.2}
textures: {c: {procedural: checker, cells: [2, 2]}}
lights:
  - {type: sun, direction: [-1, -2, -1], angle: 5}
  - {type: spot, position: [0, 4, 0], direction: [0, -1, 0], cone_angle: 40, radius: 0.3}
  - {type: area, position: [2, 3, 2], direction: [-1, -1, -1], size: [1, 2], intensity: 0.5}
  - {type: ambient, color: [0.3, 0.3, 0.4], ground_color: [0.1, 0.1, 0.1], occlusion: true}
model:
  blend:
    width: 0.5
    children:
      - point: {center: [0, 0, 0], radius: 1.5, roughness: 0.2, metallic: 1, color: "#c0a060"}
      - cone: {from: [0, 0, 0], to: [1, 1, 0], radius_from: 1, radius_to: 0.5, emission: [0.1, 0, 0], seam: [0, 0, 1]}
