# Key values of the wrong shape for their targets.
format: 1
objects:
  - name: drop
    freeform:
      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]
  - name: egg
    freeform:
      base: {shape: ellipsoid, radii: [1, 2, 1]}
timeline:
  frames: [0, 10]
  tracks:
    - target: camera.fov_y
      keys: [{frame: 0, value: [40, 40, 40]}]
    - target: camera.position
      keys: [{frame: 0, value: 4}, {frame: 5, value: [0, 4]}]
    - target: objects.drop.freeform.base
      keys: [{frame: 0, value: [-1, -1, -1, 0, 0, 0, 0, 0, 0]}]
    - target: objects.egg.freeform
      keys: [{frame: 0, value: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]}]
    - target: objects.drop.rotate
      keys: [{frame: 0, value: {x: 0}}]
    - target: background_alpha
      keys: [{frame: 0}]
