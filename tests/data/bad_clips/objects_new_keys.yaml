# visible is true or false; perturbation names are unique within their free form.
format: 1
objects:
  - name: drop
    visible: yes
    freeform:
      base: {shape: sphere, radius: 1}
      perturbations:
        - {name: bump, shape: sphere, center: [1, 0, 0], radius: 0.5, factor: 2}
        - {name: bump, shape: sphere, center: [-1, 0, 0], radius: 0.5, factor: 2}
        - {name: "", shape: sphere, center: [0, 1, 0], radius: 0.5, factor: 2}
  - name: egg
    visible: "false"
    freeform:
      base: {shape: ellipsoid, radii: [1, 2, 1]}
    morph: {from: drop, to: drop}
