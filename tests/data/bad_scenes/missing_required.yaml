# Required keys: a sphere's radius, a perturbation's factor and shape, an object's freeform,
# a point light's position, a light's type.
format: 1
lights:
  - {type: point, intensity: 10}
  - {color: [1, 1, 1]}
objects:
  - freeform:
      base: {shape: sphere}
      perturbations:
        - {shape: sphere, radius: 0.3}
        - {factor: 1}
  - name: nothing
