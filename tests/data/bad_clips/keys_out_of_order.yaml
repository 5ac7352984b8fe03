# Keys are listed in time order, one per frame; seconds count at the clip's rate (1s = 24 here).
format: 1
objects:
  - name: drop
    freeform:
      base: {shape: sphere, radius: 1}
timeline:
  fps: 24
  frames: [0, 48]
  tracks:
    - target: objects.drop.translate
      keys:
        - {frame: 0, value: [0, 0, 0]}
        - {frame: 24, value: [1, 0, 0]}
        - {frame: 12, value: [2, 0, 0]}
        - {frame: 36, value: [3, 0, 0]}
    - target: objects.drop.scale
      keys:
        - {frame: 0, value: 1}
        - {frame: 24, value: 2}
        - {frame: "1s", value: 3}
