# A ratio with a zero denominator.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
timeline:
  fps: "24/0"
  frames: [0, 10]
