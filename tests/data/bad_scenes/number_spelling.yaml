# The number grammar is strict: decimal only, no leading zeros, no leading '+', digits on both
# sides of a decimal point.
format: 1
image: {width: 0640, height: 0x1E0}
objects:
  - translate: [0o17, +1, 1.]
    rotate: [.5, 1_000, 1e]
    freeform:
      base: {shape: sphere, radius: 007}
      degree: 03
