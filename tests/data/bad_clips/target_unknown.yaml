# Targets that do not exist: each stops at its first missing segment, with the nearest name.
format: 1
materials:
  red: {color: [0.8, 0.1, 0.1]}
objects:
  - name: drop
    material: red
    freeform:
      base: {shape: sphere, radius: 1}
      perturbations:
        - {name: bump, shape: sphere, center: [1, 0, 0], radius: 0.5, factor: 2}
timeline:
  frames: [0, 10]
  tracks:
    - target: objects.drop.freeform.perturbatons[0].factor
      keys: [{frame: 0, value: 1}]
    - target: objects.dorp.translate
      keys: [{frame: 0, value: [0, 0, 0]}]
    - target: objects.drop.freeform.perturbations[1].factor
      keys: [{frame: 0, value: 1}]
    - target: objects.drop.freeform.perturbations.bmup.center
      keys: [{frame: 0, value: [0, 0, 0]}]
    - target: objects.drop.freeform.base.radii
      keys: [{frame: 0, value: [1, 1, 1]}]
    - target: camera.height
      keys: [{frame: 0, value: 2}]
    - target: objects.drop.material.diffuse
      keys: [{frame: 0, value: 0.5}]
    - target: camera.position[3]
      keys: [{frame: 0, value: 1}]
    - target: materials.red.colour
      keys: [{frame: 0, value: [1, 0, 0]}]
