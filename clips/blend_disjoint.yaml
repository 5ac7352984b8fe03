# Blends of surfaces that do not meet: two spheres of radius 0.8 whose centres are 2 apart, a
# gap of 0.4. The hard union (top left) leaves them apart; the superelliptic union (top right),
# the smooth union (bottom left) and the Pasko–Savchenko union (bottom right) bridge the gap, as
# each adds material where both functions are only slightly negative. Halfway between the
# centres each sphere's function is 1 - (1/0.8)² = -0.5625, so a bridge needs r_a = r_b above
# 1.92 (w = 2), k above 3.4, or a0 above 0.54: here 2.5, 4 and 1 (MATH.md §5: function units).
format: 1
image: {width: 1280, height: 720}
background: [0.02, 0.02, 0.03]
camera: {type: perspective, position: [0, 1.5, 9.5], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 34}
lights:
  - {type: directional, direction: [-0.4, -0.7, -1], color: [1, 0.97, 0.92], intensity: 1}
  - {type: point, position: [0, 3, 3], color: [0.5, 0.6, 0.9], intensity: 6}
materials:
  glaze: {color: [0.2, 0.5, 0.45], ambient: 0.06, diffuse: 0.75, specular: 0.6, shininess: 60}
objects:
  - name: left
    visible: false
    translate: [-1, 0, 0]
    freeform:
      base: {shape: sphere, radius: 0.8}
  - name: right
    visible: false
    translate: [1, 0, 0]
    freeform:
      base: {shape: sphere, radius: 0.8}
  - name: apart
    material: glaze
    translate: [-2.6, 1.3, 0]
    tree:
      union: [{object: left}, {object: right}]
  - name: superelliptic
    material: glaze
    translate: [2.6, 1.3, 0]
    tree:
      blend: superelliptic_union
      r_a: 2.5
      r_b: 2.5
      w: 2
      of: [{object: left}, {object: right}]
  - name: smooth
    material: glaze
    translate: [-2.6, -1.3, 0]
    tree:
      blend: smooth_union
      k: 4
      of: [{object: left}, {object: right}]
  - name: pasko
    material: glaze
    translate: [2.6, -1.3, 0]
    tree:
      blend: pasko_union
      a0: 1
      of: [{object: left}, {object: right}]
