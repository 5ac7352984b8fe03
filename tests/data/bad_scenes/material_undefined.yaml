# Objects name materials from `materials`; inline materials are checked like named ones.
format: 1
materials:
  red: {color: [0.8, 0.1, 0.1]}
  matte: {specular: 0}
objects:
  - material: rde
    freeform:
      base: {shape: sphere, radius: 1}
  - material: chrome
    freeform:
      base: {shape: sphere, radius: 1}
  - material: {color: [0.2, 0.2, 0.9], diffuse: -1, glossy: 1}
    freeform:
      base: {shape: sphere, radius: 1}
  - material: [red]
    freeform:
      base: {shape: sphere, radius: 1}
