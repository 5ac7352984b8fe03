# A blobby caffeine molecule, C8H10N4O2 (PubChem CID 2519): each of its 24 atoms a sphere of
# 0.55 times its Bondi van der Waals radius (C 1.70, N 1.55, O 1.52, H 1.20 Å, so 0.935, 0.853,
# 0.836 and 0.66 here), all joined by smooth unions (k 0.6, folded left in the file's order), in
# one material: a leaf cannot carry its own colour. One world unit is one ångström. The atom
# positions are caffeine's geometry optimised at B3LYP/6-31G(d) with Gaussian 16, the file
# examples/caffeine/opt.xyz of the yamnor/molbox-data repository on GitHub, rounded to 0.001 Å.
# The camera swings 100° about the vertical through the molecule over 5 s, keyed every 30 frames
# on its circle with automatic bezier handles.
format: 1
image: {width: 1280, height: 720}
background: [0.02, 0.02, 0.03]
camera:
  type: perspective
  position: [-11.3737, 2.0, 9.9632]
  look_at: [0.5, 0, 0]
  up: [0, 1, 0]
  fov_y: 34
lights:
  - {type: directional, direction: [-0.4, -0.7, -1], color: [1, 0.97, 0.92], intensity: 1}
  - {type: directional, direction: [0.6, -0.2, 0.8], color: [0.45, 0.5, 0.7], intensity: 0.5}
materials:
  porcelain: {color: [0.82, 0.84, 0.88], ambient: 0.06, diffuse: 0.75, specular: 0.5, shininess: 48}
objects:
  - name: caffeine
    material: porcelain
    tree:
      blend: smooth_union
      k: 0.6
      of:
        - freeform: {base: {shape: sphere, center: [3.310, 0.612, -0.229], radius: 0.935}}  # C1
        - freeform: {base: {shape: sphere, center: [2.154, -0.273, -0.282], radius: 0.853}}  # N2
        - freeform: {base: {shape: sphere, center: [2.140, -1.605, -0.543], radius: 0.935}}  # C3
        - freeform: {base: {shape: sphere, center: [0.924, -2.144, -0.521], radius: 0.853}}  # N4
        - freeform: {base: {shape: sphere, center: [0.115, -1.091, -0.228], radius: 0.935}}  # C5
        - freeform: {base: {shape: sphere, center: [0.829, 0.080, -0.072], radius: 0.935}}  # C6
        - freeform: {base: {shape: sphere, center: [0.227, 1.342, 0.241], radius: 0.935}}  # C7
        - freeform: {base: {shape: sphere, center: [0.813, 2.411, 0.390], radius: 0.836}}  # O8
        - freeform: {base: {shape: sphere, center: [-1.180, 1.216, 0.365], radius: 0.853}}  # N9
        - freeform: {base: {shape: sphere, center: [-1.947, 0.043, 0.214], radius: 0.935}}  # C10
        - freeform: {base: {shape: sphere, center: [-3.162, 0.069, 0.348], radius: 0.836}}  # O11
        - freeform: {base: {shape: sphere, center: [-1.252, -1.128, -0.090], radius: 0.853}}  # N12
        - freeform: {base: {shape: sphere, center: [-1.981, -2.384, -0.261], radius: 0.935}}  # C13
        - freeform: {base: {shape: sphere, center: [-1.950, 2.423, 0.685], radius: 0.935}}  # C14
        - freeform: {base: {shape: sphere, center: [4.205, 0.024, -0.440], radius: 0.66}}  # H15
        - freeform: {base: {shape: sphere, center: [3.208, 1.410, -0.969], radius: 0.66}}  # H16
        - freeform: {base: {shape: sphere, center: [3.391, 1.068, 0.760], radius: 0.66}}  # H17
        - freeform: {base: {shape: sphere, center: [3.051, -2.152, -0.747], radius: 0.66}}  # H18
        - freeform: {base: {shape: sphere, center: [-1.631, -3.121, 0.467], radius: 0.66}}  # H19
        - freeform: {base: {shape: sphere, center: [-3.037, -2.171, -0.107], radius: 0.66}}  # H20
        - freeform: {base: {shape: sphere, center: [-1.815, -2.779, -1.267], radius: 0.66}}  # H21
        - freeform: {base: {shape: sphere, center: [-2.493, 2.282, 1.622], radius: 0.66}}  # H22
        - freeform: {base: {shape: sphere, center: [-2.676, 2.623, -0.107], radius: 0.66}}  # H23
        - freeform: {base: {shape: sphere, center: [-1.242, 3.244, 0.772], radius: 0.66}}  # H24
timeline:
  fps: 24
  frames: [0, 120]
  tracks:
    - target: camera.position
      interpolation: bezier
      keys:
        - {frame: 0, value: [-11.3737, 2.0, 9.9632]}
        - {frame: 30, value: [-6.0506, 2.0, 14.0478]}
        - {frame: 60, value: [0.5000, 2.0, 15.5000]}
        - {frame: 90, value: [7.0506, 2.0, 14.0478]}
        - {frame: 120, value: [12.3737, 2.0, 9.9632]}
