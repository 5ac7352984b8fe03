format: 1
? [a, b]
: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
