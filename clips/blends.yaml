# The same two free forms, a sphere and an ellipsoid with a bump, joined by every operator of the
# tree format: the hard union, intersection and subtraction, a morph at s = 0.5, and each blend
# of MATH.md §5 as a union and as an intersection. The two are hidden objects that every tree
# names as leaves; each tree moves its pair to its cell of a 6 x 3 grid with a transform node.
# Left to right, top to bottom:
#   row 1: union, intersection, subtraction, morph, r_union, r_intersection
#   row 2: r0m_union, r0m_intersection, ricci_union, ricci_intersection, pasko_union,
#          pasko_intersection
#   row 3: superelliptic_union, superelliptic_intersection, liming_union, liming_intersection,
#          smooth_union, smooth_intersection
# Parameters: alpha 0, m 1, p 4, a0 0.5 with a1 = a2 = 1, r_a = r_b = 0.5 with w 2 and u 0.25,
# k 0.5 (function units: both operands are 1 at their centres and 0 on their surfaces).
format: 1
image: {width: 1280, height: 720}
background: [0.02, 0.02, 0.03]
camera: {type: perspective, position: [0, 2, 20], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}
lights:
  - {type: directional, direction: [-0.4, -0.6, -1], color: [1, 0.97, 0.92], intensity: 1}
  - {type: directional, direction: [0.7, -0.2, -0.6], color: [0.4, 0.5, 0.8], intensity: 0.5}
materials:
  steel: {color: [0.55, 0.6, 0.68], ambient: 0.06, diffuse: 0.75, specular: 0.6, shininess: 48}
objects:
  - name: ball
    visible: false
    translate: [-0.45, 0, 0]
    freeform:
      base: {shape: sphere, radius: 0.8}
  - name: egg
    visible: false
    translate: [0.45, 0, 0]
    rotate: [0, 0, 25]
    freeform:
      base: {shape: ellipsoid, radii: [0.9, 0.5, 0.5]}
      perturbations:
        - {shape: sphere, center: [0.3, 0.45, 0], radius: 0.3, factor: 2}
  - name: union
    material: steel
    tree:
      transform: {translate: [-7.5, 2.8, 0]}
      of: {union: [{object: ball}, {object: egg}]}
  - name: intersection
    material: steel
    tree:
      transform: {translate: [-4.5, 2.8, 0]}
      of: {intersection: [{object: ball}, {object: egg}]}
  - name: subtraction
    material: steel
    tree:
      transform: {translate: [-1.5, 2.8, 0]}
      of: {subtraction: [{object: ball}, {object: egg}]}
  - name: morph
    material: steel
    tree:
      transform: {translate: [1.5, 2.8, 0]}
      of: {morph: {from: {object: ball}, to: {object: egg}, s: 0.5}}
  - name: r_union
    material: steel
    tree:
      transform: {translate: [4.5, 2.8, 0]}
      of:
        blend: r_union
        alpha: 0
        of: [{object: ball}, {object: egg}]
  - name: r_intersection
    material: steel
    tree:
      transform: {translate: [7.5, 2.8, 0]}
      of:
        blend: r_intersection
        alpha: 0
        of: [{object: ball}, {object: egg}]
  - name: r0m_union
    material: steel
    tree:
      transform: {translate: [-7.5, 0, 0]}
      of:
        blend: r0m_union
        m: 1
        of: [{object: ball}, {object: egg}]
  - name: r0m_intersection
    material: steel
    tree:
      transform: {translate: [-4.5, 0, 0]}
      of:
        blend: r0m_intersection
        m: 1
        of: [{object: ball}, {object: egg}]
  - name: ricci_union
    material: steel
    tree:
      transform: {translate: [-1.5, 0, 0]}
      of:
        blend: ricci_union
        p: 4
        of: [{object: ball}, {object: egg}]
  - name: ricci_intersection
    material: steel
    tree:
      transform: {translate: [1.5, 0, 0]}
      of:
        blend: ricci_intersection
        p: 4
        of: [{object: ball}, {object: egg}]
  - name: pasko_union
    material: steel
    tree:
      transform: {translate: [4.5, 0, 0]}
      of:
        blend: pasko_union
        a0: 0.5
        a1: 1
        a2: 1
        of: [{object: ball}, {object: egg}]
  - name: pasko_intersection
    material: steel
    tree:
      transform: {translate: [7.5, 0, 0]}
      of:
        blend: pasko_intersection
        a0: 0.5
        a1: 1
        a2: 1
        of: [{object: ball}, {object: egg}]
  - name: superelliptic_union
    material: steel
    tree:
      transform: {translate: [-7.5, -2.8, 0]}
      of:
        blend: superelliptic_union
        r_a: 0.5
        r_b: 0.5
        w: 2
        of: [{object: ball}, {object: egg}]
  - name: superelliptic_intersection
    material: steel
    tree:
      transform: {translate: [-4.5, -2.8, 0]}
      of:
        blend: superelliptic_intersection
        r_a: 0.5
        r_b: 0.5
        w: 2
        of: [{object: ball}, {object: egg}]
  - name: liming_union
    material: steel
    tree:
      transform: {translate: [-1.5, -2.8, 0]}
      of:
        blend: liming_union
        r_a: 0.5
        r_b: 0.5
        u: 0.25
        of: [{object: ball}, {object: egg}]
  - name: liming_intersection
    material: steel
    tree:
      transform: {translate: [1.5, -2.8, 0]}
      of:
        blend: liming_intersection
        r_a: 0.5
        r_b: 0.5
        u: 0.25
        of: [{object: ball}, {object: egg}]
  - name: smooth_union
    material: steel
    tree:
      transform: {translate: [4.5, -2.8, 0]}
      of:
        blend: smooth_union
        k: 0.5
        of: [{object: ball}, {object: egg}]
  - name: smooth_intersection
    material: steel
    tree:
      transform: {translate: [7.5, -2.8, 0]}
      of:
        blend: smooth_intersection
        k: 0.5
        of: [{object: ball}, {object: egg}]
