# The seed's claim (§3) that set operations on quadrics make polyhedra: a cube is the
# intersection of three slabs, 1 - x² >= 0, 1 - y² >= 0 and 1 - z² >= 0, three quadrics and two
# min operations. The camera looks at it along a direction near its diagonal, so that three faces
# show. Each slab is unbounded, and a tree's box intersects its operands' boxes rather than their
# sets, so the cube gives its own bounds.
format: 1
image: {width: 1280, height: 720}
background: [0.02, 0.02, 0.03]
camera: {type: perspective, position: [3.9, 3.1, 4.8], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 36}
lights:
  - {type: directional, direction: [-0.3, -1, -0.5], color: [1, 0.97, 0.92], intensity: 1}
  - {type: point, position: [5, 1, 1], color: [0.5, 0.6, 0.9], intensity: 10}
objects:
  - name: cube
    material: {color: [0.75, 0.3, 0.12], ambient: 0.06, diffuse: 0.8, specular: 0.3, shininess: 24}
    bounds: {min: [-1.05, -1.05, -1.05], max: [1.05, 1.05, 1.05]}
    tree:
      intersection:
        - freeform: {base: [-1, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
        - freeform: {base: [0, -1, 0, 0, 0, 0, 0, 0, 0, 1]}
        - freeform: {base: [0, 0, -1, 0, 0, 0, 0, 0, 0, 1]}
