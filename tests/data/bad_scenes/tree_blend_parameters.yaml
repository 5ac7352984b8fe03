# Blend names, required parameters and their ranges; a morph node's s.
format: 1
objects:
  - name: params
    tree:
      union:
        - {blend: smoth_union, k: 1, of: [{object: ball}, {object: ball}]}
        - {blend: wobble, of: [{object: ball}, {object: ball}]}
        - {blend: r_union, alpha: -1, of: [{object: ball}, {object: ball}]}
        - {blend: r_intersection, alpha: 1.5, of: [{object: ball}, {object: ball}]}
        - {blend: r0m_union, m: -1, of: [{object: ball}, {object: ball}]}
        - {blend: ricci_intersection, p: 0, of: [{object: ball}, {object: ball}]}
        - {blend: pasko_union, a1: 0, a2: -2, of: [{object: ball}, {object: ball}]}
        - {blend: pasko_intersection, a0: big, of: [{object: ball}, {object: ball}]}
        - {blend: superelliptic_union, r_a: 0, r_b: -1, w: 0.5, of: [{object: ball}, {object: ball}]}
        - {blend: liming_intersection, u: 0.5, of: [{object: ball}, {object: ball}]}
        - {blend: liming_union, u: 0, of: [{object: ball}, {object: ball}]}
        - {blend: smooth_intersection, of: [{object: ball}, {object: ball}]}
        - {blend: smooth_union, k: 0, of: [{object: ball}, {object: ball}]}
        - {blend: [smooth_union], of: [{object: ball}, {object: ball}]}
        - morph: {from: {object: ball}, to: {object: ball}, s: 1.5}
  - name: ball
    visible: false
    freeform:
      base: {shape: sphere, radius: 1}
