# An object leaf names a free-form object of the scene: not a missing one, a morph, a tree or the
# tree itself. A morph does not blend a tree either.
format: 1
objects:
  - name: ball
    visible: false
    freeform:
      base: {shape: sphere, radius: 1}
  - name: mix
    morph: {from: ball, to: leaves}
  - name: leaves
    tree:
      union:
        - object: bal
        - object: mix
        - object: other
        - object: leaves
        - object: [ball]
  - name: other
    tree:
      union: [{object: ball}, {object: ball}]
