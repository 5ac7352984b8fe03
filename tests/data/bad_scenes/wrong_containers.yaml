# Sections of the wrong kind.
format: 1
image: 640
lights: {type: point, position: [0, 4, 0]}
materials: [red]
objects:
  - 42
  - name: [a, b]
    freeform: [1, 2, 3]
  - freeform:
      base: {shape: sphere, radius: 1}
      perturbations: {shape: sphere, radius: 1, factor: 1}
