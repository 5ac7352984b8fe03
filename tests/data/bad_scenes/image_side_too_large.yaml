format: 1
image: {width: 32769, height: 2.5}
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
