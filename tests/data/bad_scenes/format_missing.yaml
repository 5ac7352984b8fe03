# The format line is required.
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
