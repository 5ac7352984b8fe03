format: 1
image:
  width: 0
  height: -480
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
