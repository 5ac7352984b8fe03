# The camera looks at its own position.
format: 1
camera:
  position: [1, 2, 3]
  look_at: [1, 2, 3]
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
