# Key values obey the rules their values obey in a scene.
format: 1
objects:
  - name: drop
    freeform:
      base: {shape: sphere, radius: 1}
timeline:
  frames: [0, 10]
  tracks:
    - target: objects.drop.freeform.base.radius
      keys: [{frame: 0, value: 1}, {frame: 10, value: -1}]
    - target: lights[0].color
      keys: [{frame: 0, value: [1, -0.5, 1]}]
    - target: camera.fov_y
      keys: [{frame: 0, value: 200}]
    - target: camera.up
      keys: [{frame: 0, value: [0, 0, 0]}]
    - target: objects.drop.scale
      keys: [{frame: 0, value: 0}, {frame: 5, value: [1, 0, 1]}]
    - target: background
      keys: [{frame: 0, value: [0, .5, 0]}]
