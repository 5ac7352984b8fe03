# Quadrics have exactly 10 coefficients.
format: 1
objects:
  - freeform:
      base: [-1, -1, -1, 0, 0, 0, 0, 0, 1]
      perturbations:
        - {quadric: [-4, -4, -4, 0, 0, 0, 6.4, 0, 0, -1.56, 0], factor: 3}
        - {quadric: -1, factor: 3}
  - freeform:
      base: sphere
