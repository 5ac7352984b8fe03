# Only ellipsoids bound themselves: a cylinder base, or a positive paraboloid perturbation, needs
# bounds. A negative one does not, and neither does a cylinder clipped by a box.
format: 1
objects:
  - name: pillar
    freeform:
      base: {shape: cylinder, radius: 1}
  - name: horn
    freeform:
      base: {shape: sphere, radius: 1}
      perturbations:
        - {shape: paraboloid, axis: [1, 0, 0], radius: 0.5, factor: 2}
        - {shape: plane, normal: [0, 1, 0], factor: -1}
  - name: fine
    bounds: {min: [-1, -1, -1], max: [1, 1, 1]}
    freeform:
      base: {shape: cylinder, radius: 1}
  - name: ground
    freeform:
      base: {shape: plane, normal: [0, 1, 0]}
