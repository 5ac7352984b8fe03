# Sizes of shapes are > 0.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 0}
      perturbations:
        - {shape: sphere, radius: -0.5, factor: 1}
        - {shape: ellipsoid, radii: [1, 0, -1], factor: 1}
        - {shape: cylinder, radius: -1, factor: -1}
        - {shape: hyperboloid, radius: 1, height: 0, sheets: 3, factor: -1}
        - {shape: cone, angle: 90, factor: -1}
        - {shape: paraboloid, axis: [0, 0, 0], radius: 1, factor: -1}
        - {shape: plane, normal: [0, 0, 0], factor: -1}
