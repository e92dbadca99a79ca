# The (u, v) layout of each skeleton type, shown with the grid-star-letters texture (an 8 × 4
# grid in (u, v), a star and the letters "BLOBTEX"): left to right a point, a line, a cone, a
# circle and a poly-line, each alone (a union: no blending), seen from +z. u runs clockwise
# about each axis seen from outside, so the texture is painted mirrored and its letters read
# correctly on the model; v runs up the axis (around the tube, for the circle). Rendered into
# docs/figures/.
camera: {eye: [0, 0, 26], target: [0, 0, 0], fov: 24}
image: {width: 800, height: 300, spp: 9}
background: [1, 1, 1]
textures:
  fig7: {file: "builtin:fig7.png"}
lights:
  - {type: directional, direction: [-0.3, -0.4, -1], intensity: 0.8}
  - {type: ambient, color: [1, 1, 1], intensity: 0.35}
model:
  union:
    - point: {name: point, center: [-8, 0, 0], radius: 3.2, texture: fig7}
    - line: {name: line, from: [-4, -2, 0], to: [-4, 2, 0], radius: 2.4, texture: fig7}
    - cone: {name: cone, from: [0, -2, 0], to: [0, 2.2, 0], radius_from: 3, radius_to: 1.4, texture: fig7}
    - circle: {name: circle, center: [4.6, 0, 0], normal: [0, 0, 1], circle_radius: 1.6, radius: 1.6, texture: fig7}
    - polyline: {name: polyline, points: [[8.2, -2.2, 0], [9.2, -0.4, 0], [8.4, 1.0, 0], [9.4, 2.4, 0]], radius: 1.8, texture: fig7}
