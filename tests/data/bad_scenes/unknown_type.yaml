# Names of shapes, camera projections and light types are checked, with a suggestion when one
# is close.
format: 1
camera: {type: fisheye}
lights:
  - {type: spot, position: [0, 4, 0]}
  - {type: pointt, position: [0, 4, 0]}
objects:
  - freeform:
      base: {shape: torus, radius: 1}
      perturbations:
        - {shape: spere, radius: 1, factor: 1}
