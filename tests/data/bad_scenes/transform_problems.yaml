# Scales are nonzero; vectors have three numbers; transforms too extreme for a double overflow.
format: 1
objects:
  - scale: [1, 0, 1]
    rotate: [0, 90]
    freeform:
      base: {shape: sphere, radius: 1, scale: 0}
  - translate: [1e300, 0, 0]
    scale: 1e-300
    freeform:
      base: {shape: sphere, radius: 1}
  - scale: {x: 1}
    freeform:
      base: {shape: sphere, radius: 1}
