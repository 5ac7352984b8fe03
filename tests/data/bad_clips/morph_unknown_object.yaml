# Morphs blend two free forms that the scene names.
format: 1
objects:
  - name: ball
    visible: false
    freeform:
      base: {shape: sphere, radius: 1}
  - name: egg
    visible: no
    freeform:
      base: {shape: ellipsoid, radii: [1, 1.5, 1]}
  - name: m1
    morph: {from: bal, to: egg, s: 1.5}
  - name: m2
    morph: {from: m1, to: m2}
    material: red
  - name: m3
    morph: {to: ball, s: "0.5"}
timeline:
  frames: [0, 10]
  tracks:
    - target: objects.m1.morph.s
      keys: [{frame: 0, value: 0}, {frame: 10, value: 2}]
