# A cup on a table: a tapered body hollowed by CSG difference, a circle for a handle blended
# onto it, a checker texture on the body's own (u, v), a warm key light, a cool fill and a
# bright overcast sky.
camera: {auto: true, fov: 30}
image: {width: 640, height: 480, spp: 16}
sky: {zenith: [0.9, 0.88, 0.85], horizon: [0.98, 0.97, 0.95], strength: 0.45}
ground: {height: 0, texture: {name: wood, scale: [0.25, 0.5]}}
textures:
  wood: {procedural: checker, cells: [1, 8], colors: [[0.62, 0.45, 0.3], [0.55, 0.39, 0.26]]}
  glaze: {procedural: checker, cells: [16, 6], colors: [[0.93, 0.93, 0.9], [0.2, 0.38, 0.62]]}
lights:
  - {type: point, position: [5, 8, 6], radius: 1.2, intensity: 0.9, color: [1, 0.95, 0.88]}
  - {type: directional, direction: [0.7, -0.4, -0.3], angle: 20, intensity: 0.25, color: [0.8, 0.87, 1]}
model:
  blend:
    - difference:
        - cone: {name: body, from: [0, 0.55, 0], to: [0, 2.6, 0], radius_from: 1.9, radius_to: 2.3, strength: 3, texture: glaze, specular: 0.6, shininess: 80}
        - cone: {name: hollow, from: [0, 1.1, 0], to: [0, 4.0, 0], radius_from: 1.5, radius_to: 1.95, strength: 3}
    - circle: {name: handle, center: [1.85, 1.65, 0], normal: [0, 0, 1], circle_radius: 0.62, radius: 0.42, strength: 3, color: "#eeeee6", specular: 0.6, shininess: 80}
