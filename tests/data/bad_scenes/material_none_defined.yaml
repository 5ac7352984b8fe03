format: 1
objects:
  - material: red
    freeform:
      base: {shape: sphere, radius: 1}
