# A word where a number belongs.
format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: big}
      degree: three
