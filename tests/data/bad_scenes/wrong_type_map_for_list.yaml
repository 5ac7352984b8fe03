# A map where a list of three numbers belongs, and a list where a map belongs.
format: 1
camera:
  position: {x: 0, y: 0, z: 4}
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
    translate: 1
    bounds: [[-1, -1, -1], [1, 1, 1]]
