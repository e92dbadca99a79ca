textures: {grid: {procedural: checker, cells: [8, 4]}}
mapping: direct
model:
  blend:
    - twist: {rate: 40, child: {blend: [{line: {from: [0.4, -1, 0], to: [0.4, 1, 0], radius: 0.8, texture: grid}}, {point: {center: [0, 0, 0.5], radius: 1}}]}}
    - transform: {translate: [2, 0, 0], rotate: {axis: [0, 0, 1], degrees: 30}, scale: [1, 0.5, 1], child: {bend: {rate: 20, child: {line: {from: [0, -1, 0], to: [0, 2, 0], radius: 0.6}}}}}
    - taper: {from: -1, to: 1, scale_from: 1.3, scale_to: 0.6, child: {polyline: {points: [[-1, -1, 0], [0, 1, 0], [1, -1, 0.5]], radius: 0.7}}}
