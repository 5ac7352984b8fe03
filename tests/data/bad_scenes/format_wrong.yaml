format: 2
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
