iso: 0.4
model:
  union:
    - difference:
        - point: {center: [0, 0, 0], radius: 3}
        - intersection: [{point: {center: [0.8, 0.5, 0.6], radius: 2.4}}, {point: {center: [1.2, 0.5, 0.6], radius: 2.4}}]
    - circle: {center: [1.5, 0, 0], normal: [0, 0, 1], circle_radius: 0.6, radius: 0.5}
    - ricci: {n: 2, children: [{point: {center: [0, 2, 0], radius: 1}}, {cone: {from: [0, 2, 0], to: [1, 3, 0], radius_from: 1, radius_to: 0.5}}]}
    - controlled: {edges: [[0, 1]], children: [{point: {center: [-2, 0, 0], radius: 1}}, {point: {center: [-2.5, 0.5, 0], radius: 1}}]}
