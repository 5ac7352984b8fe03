# fps spelt as text.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
timeline:
  fps: 24fps
  frames: [0, 10]
