# Blend width, a guide: pairs of equal points (support radius R = 1; alone, each surface has
# radius R/2) at centre distances 1.0, 1.2, 1.4 and 1.6 R, left to right, in blends of width
# 0.5, 1 (the default) and 2, top to bottom. A plain blend bridges the pair up to 1.33 R; a
# width of 0.5 only up to 1.15 R, a width of 2 up to 1.74 R. Rendered into docs/figures/.
camera: {eye: [0, 0, 32], target: [0, 0, 0], fov: 16}
image: {width: 640, height: 360, spp: 9}
background: [1, 1, 1]
lights:
  - {type: directional, direction: [-0.4, -0.6, -1], angle: 6, intensity: 0.85}
  - {type: ambient, color: [0.8, 0.85, 0.95], intensity: 0.3}
model:
  union:
    - blend: {width: 0.5, children: [{point: {center: [-5.30, 2.6, 0], radius: 1, color: "#3f7fd0"}}, {point: {center: [-4.30, 2.6, 0], radius: 1, color: "#3f7fd0"}}]}
    - blend: {width: 0.5, children: [{point: {center: [-2.20, 2.6, 0], radius: 1, color: "#3f7fd0"}}, {point: {center: [-1.00, 2.6, 0], radius: 1, color: "#3f7fd0"}}]}
    - blend: {width: 0.5, children: [{point: {center: [0.90, 2.6, 0], radius: 1, color: "#3f7fd0"}}, {point: {center: [2.30, 2.6, 0], radius: 1, color: "#3f7fd0"}}]}
    - blend: {width: 0.5, children: [{point: {center: [4.00, 2.6, 0], radius: 1, color: "#3f7fd0"}}, {point: {center: [5.60, 2.6, 0], radius: 1, color: "#3f7fd0"}}]}
    - blend: {width: 1, children: [{point: {center: [-5.30, 0.0, 0], radius: 1, color: "#e0a030"}}, {point: {center: [-4.30, 0.0, 0], radius: 1, color: "#e0a030"}}]}
    - blend: {width: 1, children: [{point: {center: [-2.20, 0.0, 0], radius: 1, color: "#e0a030"}}, {point: {center: [-1.00, 0.0, 0], radius: 1, color: "#e0a030"}}]}
    - blend: {width: 1, children: [{point: {center: [0.90, 0.0, 0], radius: 1, color: "#e0a030"}}, {point: {center: [2.30, 0.0, 0], radius: 1, color: "#e0a030"}}]}
    - blend: {width: 1, children: [{point: {center: [4.00, 0.0, 0], radius: 1, color: "#e0a030"}}, {point: {center: [5.60, 0.0, 0], radius: 1, color: "#e0a030"}}]}
    - blend: {width: 2, children: [{point: {center: [-5.30, -2.6, 0], radius: 1, color: "#c04848"}}, {point: {center: [-4.30, -2.6, 0], radius: 1, color: "#c04848"}}]}
    - blend: {width: 2, children: [{point: {center: [-2.20, -2.6, 0], radius: 1, color: "#c04848"}}, {point: {center: [-1.00, -2.6, 0], radius: 1, color: "#c04848"}}]}
    - blend: {width: 2, children: [{point: {center: [0.90, -2.6, 0], radius: 1, color: "#c04848"}}, {point: {center: [2.30, -2.6, 0], radius: 1, color: "#c04848"}}]}
    - blend: {width: 2, children: [{point: {center: [4.00, -2.6, 0], radius: 1, color: "#c04848"}}, {point: {center: [5.60, -2.6, 0], radius: 1, color: "#c04848"}}]}
