# A textured ring standing on a reflective floor, lit by a soft area light and a rim light:
# the circle skeleton's own (u, v) carries the checker around and across the tube; a dim sky
# lights it from everywhere else.
camera: {auto: true, fov: 30}
image: {width: 640, height: 480, spp: 16}
sky: {zenith: [0.18, 0.2, 0.26], horizon: [0.55, 0.56, 0.6]}
ground: {height: 0, color: [0.32, 0.32, 0.35], reflection: 0.25}
textures:
  bands: {procedural: checker, cells: [24, 4], colors: [[0.95, 0.75, 0.2], [0.55, 0.12, 0.1]]}
lights:
  - {type: area, position: [3, 7, 5], direction: [-0.35, -0.75, -0.55], size: [4, 4], intensity: 1.0}
  - {type: point, position: [-6, 3, -4], radius: 0.5, intensity: 0.4, color: [0.7, 0.8, 1]}
model:
  circle: {name: ring, center: [0, 2.15, 0], normal: [0.3, 0, 1], circle_radius: 1.6, radius: 1.1, texture: bands, specular: 0.5, shininess: 60}
