# A value takes one track: the same target twice, a component of an animated vector, a part of
# an animated free-form state.
format: 1
objects:
  - name: drop
    freeform:
      base: {shape: sphere, radius: 1}
      perturbations:
        - {name: bump, shape: sphere, center: [1, 0, 0], radius: 0.5, factor: 2}
timeline:
  frames: [0, 10]
  tracks:
    - target: objects.drop.translate
      keys: [{frame: 0, value: [0, 0, 0]}]
    - target: objects[0].translate[1]
      keys: [{frame: 0, value: 1}]
    - target: objects.drop.freeform.perturbations.bump.factor
      keys: [{frame: 0, value: 1}]
    - target: objects.drop.freeform
      keys:
        - frame: 0
          value: {base: {shape: sphere, radius: 1}}
    - target: objects.drop.translate
      keys: [{frame: 0, value: [1, 0, 0]}]
