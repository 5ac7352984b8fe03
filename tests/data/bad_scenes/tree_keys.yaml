# Keys valid in some tree node, only not in this one, and keys valid nowhere.
format: 1
objects:
  - name: keys
    tree:
      union:
        - {object: ball, translate: [1, 0, 0]}
        - {freeform: {base: {shape: sphere, radius: 1}}, k: 1}
        - {intersection: [{object: ball}, {object: ball}], of: [{object: ball}]}
        - blend: r_union
          k: 0.5
          of: [{object: ball}, {object: ball}]
        - transform: {translate: [1, 0, 0], rotation: [0, 0, 1]}
          of: {object: ball}
          scale: 2
        - morph: {from: {object: ball}, to: {object: ball}, t: 0.5}
        - {object: ball, colour: [1, 0, 0]}
  - name: ball
    visible: false
    freeform:
      base: {shape: sphere, radius: 1}
