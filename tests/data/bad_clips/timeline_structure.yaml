# Unknown and missing keys of a timeline, a track and a key.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
timeline:
  frames: [0, 10]
  fsp: 24
  tracks:
    - target: camera.fov_y
      keys: []
    - traget: camera.fov_y
      keys: [{frame: 0, value: 30}]
    - target: camera.position
    - target: camera.look_at
      keys:
        - {frame: 0, value: [0, 0, 0], interp: linear}
        - {value: [1, 0, 0]}
        - {frame: 10}
    - camera.up
