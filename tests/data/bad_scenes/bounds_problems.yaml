# Boxes: both corners, min below max, and a box that meets the solid.
format: 1
objects:
  - bounds: {min: [-1, -1, -1]}
    freeform:
      base: {shape: sphere, radius: 1}
  - bounds: {min: [1, -1, -1], max: [-1, 1, 1]}
    freeform:
      base: {shape: sphere, radius: 1}
  - bounds: {min: [5, 5, 5], max: [6, 6, 6]}
    freeform:
      base: {shape: sphere, radius: 1}
  - bounds: {min: [-1, -1, -1], max: [1, 1, 1], mid: [0, 0, 0]}
    freeform:
      base: {shape: sphere, radius: 1}
