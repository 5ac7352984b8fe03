# Integers are held from key to key: only constant interpolation and extrapolation.
format: 1
objects:
  - name: drop
    freeform:
      base: {shape: sphere, radius: 1}
      perturbations:
        - {shape: hyperboloid, radius: 0.3, height: 1, factor: -1}
    bounds: {min: [-2, -2, -2], max: [2, 2, 2]}
timeline:
  frames: [0, 10]
  extrapolate: linear
  tracks:
    - target: objects.drop.freeform.degree
      interpolation: linear
      keys: [{frame: 0, value: 3}, {frame: 10, value: 4}]
    - target: image.width
      extrapolate: linear
      keys: [{frame: 0, value: 320}, {frame: 5, value: 640, interpolation: bezier}]
    - target: objects.drop.freeform.perturbations[0].sheets
      keys: [{frame: 0, value: 1}, {frame: 5, value: 2.5}, {frame: 10, value: 3}]
