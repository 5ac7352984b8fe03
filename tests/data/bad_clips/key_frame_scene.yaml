# At each key the scene must build: a coefficient keyed so that the base is no longer an
# ellipsoid leaves the object unbounded, and a keyed camera can lose its view.
format: 1
objects:
  - name: drop
    freeform:
      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]
timeline:
  frames: [0, 20]
  tracks:
    - target: objects.drop.freeform.base[0]
      keys: [{frame: 0, value: -1}, {frame: 10, value: 1}, {frame: 20, value: -1}]
    - target: camera.position
      keys: [{frame: 0, value: [0, 0, 4]}, {frame: 20, value: [0, 0, 0]}]
    - target: camera.up
      keys: [{frame: 5, value: [0, 0, 1]}]
