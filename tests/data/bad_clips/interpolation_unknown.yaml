# Interpolation and extrapolation names that do not exist, with the nearest valid one.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
timeline:
  frames: [0, 10]
  extrapolate: lineer
  tracks:
    - target: camera.fov_y
      interpolation: sine_inout
      keys:
        - {frame: 0, value: 40, interpolation: Bezier}
        - {frame: 5, value: 30, interpolation: wobble}
        - {frame: 10, value: 20, interpolation: elastic}
    - target: camera.position
      extrapolate: cyclic
      keys: [{frame: 0, value: [0, 0, 4]}]
