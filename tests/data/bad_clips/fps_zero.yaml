# fps must be positive.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
timeline:
  fps: 0
  frames: [0, 10]
