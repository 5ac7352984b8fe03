# fps must be positive, as a whole number or as a ratio.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
timeline:
  fps: -30000/1001
  frames: [0, 10]
