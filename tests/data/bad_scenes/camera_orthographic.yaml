# An orthographic camera has a height, not a field of view; its up must be nonzero.
format: 1
camera:
  type: orthographic
  height: 0
  fov_y: 30
  up: [0, 0, 0]
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
