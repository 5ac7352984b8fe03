# A tree node is a map with exactly one kind key; a misspelt kind is suggested, not also missing.
format: 1
objects:
  - name: nothing
    tree: {of: [{object: ball}, {object: ball}]}
  - name: two
    tree:
      union: [{object: ball}, {object: ball}]
      blend: smooth_union
  - name: misspelt
    tree:
      intersection:
        - {unoin: [{object: ball}, {object: ball}]}
        - {object: ball, freeform: {base: {shape: sphere, radius: 1}}}
  - name: empty
    tree:
  - name: listed
    tree: [{object: ball}]
  - name: ball
    visible: false
    freeform:
      base: {shape: sphere, radius: 1}
