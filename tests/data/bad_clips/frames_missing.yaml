# A timeline needs its frame range.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
timeline:
  fps: 24
