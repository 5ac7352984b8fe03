# A frame range is a list of two frames.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
timeline:
  frames: [5]
