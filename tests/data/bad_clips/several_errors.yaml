# Every problem of the scene and its timeline is reported, in file order.
format: 1
camera: {fov_y: 200}
objects:
  - name: drop
    freeform:
      base: {shape: spere, radius: 1}
  - name: egg
    freeform:
      base: {shape: ellipsoid, radii: [1, 2, 1]}
timeline:
  fps: 0
  frames: [10, 0]
  tracks:
    - target: objects.drop.freeform.base.radius
      keys: [{frame: 0, value: 2}]
    - target: objects.egg.freeform.base.radius
      keys: [{frame: 0, value: 2}]
    - target: objects.egg.translate
      interpolation: bounce_inout
      keys: [{frame: 5, value: [0, 0, 0]}, {frame: 2, value: [0, 1, 0]}]
