# Bezier handles that would make time run backwards: the wrong sign, or past the neighbouring key.
# A handle beside a segment that is not bezier is kept and has no effect.
format: 1
objects:
  - name: drop
    freeform:
      base: {shape: sphere, radius: 1}
timeline:
  frames: [0, 100]
  tracks:
    - target: camera.fov_y
      interpolation: bezier
      keys:
        - {frame: 0, value: 40, out: [-4, 1]}
        - {frame: 20, value: 30, in: [4, 0], out: [30, 0]}
        - {frame: 40, value: 35, in: [-25, 0]}
        - {frame: 60, value: 30, interpolation: linear, out: [5, 1]}
        - {frame: 80, value: 30, in: [-5, 1]}
    - target: objects.drop.translate
      interpolation: bezier
      keys:
        - {frame: 0, value: [0, 0, 0], in: [-5, [0, 0, 0]], out: [5, [1, 0]]}
        - {frame: 20, value: [1, 0, 0], in: [-5, 1], out: [5, [0, 0, 0]]}
