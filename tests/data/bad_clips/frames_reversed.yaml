# An empty frame range: the first frame is after the last.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
timeline:
  fps: 24
  frames: [239, 0]
