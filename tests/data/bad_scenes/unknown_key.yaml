# Misspelt keys are reported with the nearest valid key; others plainly.
format: 1
camara: {position: [0, 0, 5]}
objects:
  - name: ball
    colour: [1, 0, 0]
    freeform:
      base: {shape: sphere, raduis: 1}
      wobble: 3
