model:
  blend:
    - point: {center: [0, 0, 0], radius: 2, color: [0.955, 0.485, 0.349]}
    - line: {from: [1, -1, 0], to: [1, 1, 0.5], radius: 1.2, kernel: cubic}
