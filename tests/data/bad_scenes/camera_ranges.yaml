# Field of view in (0, 180) degrees; an orthographic height > 0 and a zero up.
format: 1
camera: {type: perspective, fov_y: 180}
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
