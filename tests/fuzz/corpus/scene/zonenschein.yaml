camera: {eye: [0, 0, 9], target: [0, 0, 0], fov: 40}
image: {width: 64, height: 48, spp: 1}
lights: [{position: [6, 8, 10], color: [1, 1, 1]}]
textures: {fig7: {file: "builtin:fig7.png"}, uv: {procedural: uv}}
auxiliary: {cylinder: {from: [0, -3, 0], to: [0, 3, 0], radius: 2}, texture: fig7}
mapping: zonenschein-global
model:
  blend:
    - point: {name: C, center: [0, 0, 0], radius: 2.4, texture: uv}
    - line: {name: arm, from: [0, -2.4, 0], to: [0, -0.2, 0], radius: 1.4, texture: fig7, strength: 0.8}
