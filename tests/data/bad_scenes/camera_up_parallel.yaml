# The view direction is -z; an up of [0, 0, -2] has no component across it.
format: 1
camera:
  position: [0, 0, 4]
  look_at: [0, 0, 0]
  up: [0, 0, -2]
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
