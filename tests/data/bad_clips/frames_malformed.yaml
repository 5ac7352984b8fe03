# A frame range is two whole frames; seconds count when they come to whole frames.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
timeline:
  fps: 30000/1001
  frames: [0, "1.5s"]
  tracks:
    - target: camera.fov_y
      keys: [{frame: 0, value: 40}, {frame: soon, value: 30}]
