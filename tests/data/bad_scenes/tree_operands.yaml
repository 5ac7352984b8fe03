# Unions, intersections and blends take two or more operands, a subtraction exactly two, a
# transform one; morphs need both sides.
format: 1
objects:
  - name: counts
    tree:
      union:
        - union: [{object: ball}]
        - intersection: []
        - subtraction: [{object: ball}, {object: ball}, {object: ball}]
        - {blend: smooth_union, k: 1, of: [{object: ball}]}
        - {blend: smooth_union, k: 1}
        - transform: {scale: 2}
        - transform: {scale: 2}
          of: [{object: ball}]
        - morph: {to: {object: ball}}
        - union: {a: {object: ball}}
  - name: ball
    visible: false
    freeform:
      base: {shape: sphere, radius: 1}
