# A decimal rate is refused, with the NTSC ratio it is near; seconds then cannot become frames
# and are not reported again.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
timeline:
  fps: 29.97
  frames: [0, 10]
  tracks:
    - target: camera.fov_y
      keys: [{frame: 0, value: 40}, {frame: "0.2s", value: 30}]
