# Free-form states interpolate number by number: the same kind of base, the same perturbations
# (by name, or by position when unnamed), each of the same kind.
format: 1
objects:
  - name: drop
    freeform:
      base: {shape: sphere, radius: 1}
timeline:
  frames: [0, 20]
  tracks:
    - target: objects.drop.freeform
      keys:
        - frame: 0
          value:
            base: {shape: sphere, radius: 1}
            perturbations:
              - {name: tip, shape: sphere, center: [1, 0, 0], radius: 0.3, factor: 2}
              - {shape: sphere, center: [0, 1, 0], radius: 0.3, factor: 2}
        - frame: 10
          value:
            base: {shape: ellipsoid, radii: [1, 1, 1]}
            perturbations:
              - {shape: ellipsoid, center: [0, 1, 0], radii: [0.3, 0.3, 0.3], factor: 2}
              - {name: top, shape: sphere, center: [1, 0, 0], radius: 0.3, factor: 2}
        - frame: 20
          value:
            base: {shape: sphere, radius: 1}
            perturbations:
              - {name: tip, shape: sphere, center: [1, 0, 0], radius: 0.3, factor: 2}
              - {shape: sphere, center: [0, 1, 0], radius: 0.3, factor: 2}
          out: [2, 0]
        - frame: 30
          value:
            base: {shape: sphere, radius: 1}
            perturbations:
              - {name: tip, shape: sphere, center: [1, 0, 0], radius: 0.3, factor: 2}
              - {shape: sphere, center: [0, 1, 0], radius: 0, factor: 2}
        - frame: 40
          value:
            base: {shape: sphere, radius: 1}
            perturbations:
              - {name: tip, shape: plane, normal: [1, 0, 0], factor: 2}
              - {shape: sphere, center: [0, 1, 0], radius: 0.3, factor: 2}
