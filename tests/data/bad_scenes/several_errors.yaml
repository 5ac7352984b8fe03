# Every problem in the file is reported, in file order, not only the first.
format: 1
image: {width: 640, height: 0}
background: [0, 0]
camera:
  position: [0, 0, 4]
  fov_y: -5
lights:
  - {type: directional, direction: [0, 0, 0], intensity: -1}
materials:
  red: {color: [1, -0.1, 0], shininess: bright}
objects:
  - name: first
    material: green
    scale: 0
    freeform:
      base: {shape: ellipsoid, radii: [1, 2]}
      degree: 12
      perturbations:
        - {quadric: [0, 0, 0, 0, 0, 0, 0, 0, 0, 1], factor: .inf}
  - name: first
    freeform:
      base: {shape: sphere, radius: 1, centre: [0, 0, 0]}
