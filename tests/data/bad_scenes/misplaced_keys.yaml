# Keys that are valid elsewhere, only not here.
format: 1
camera: {type: perspective, height: 2}
lights:
  - {type: directional, position: [0, 4, 0]}
  - {type: point, position: [0, 4, 0], direction: [0, -1, 0]}
objects:
  - freeform:
      base: {shape: sphere, radius: 1, factor: 2}
      perturbations:
        - {shape: sphere, radius: 0.5, radii: [1, 1, 1], factor: 1}
        - {quadric: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1], center: [0, 0, 0], factor: 1}
        - {quadric: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1], shape: sphere, radius: 1, factor: 1}
