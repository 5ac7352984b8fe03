# A tree's box comes from its leaves and operators: an unbounded leaf kept by a union, or slabs
# that only intersect one another, need bounds; a box from the file must meet the tree's; a tree
# whose box is empty has no solid. A wrong material does not stop the check; a broken leaf does.
format: 1
objects:
  - name: floor
    tree:
      union:
        - freeform: {base: {shape: plane, normal: [0, 1, 0]}}
        - freeform: {base: {shape: sphere, radius: 1}}
  - name: cube
    tree:
      intersection:
        - freeform: {base: [-1, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
        - freeform: {base: [0, -1, 0, 0, 0, 0, 0, 0, 0, 1]}
        - freeform: {base: [0, 0, -1, 0, 0, 0, 0, 0, 0, 1]}
  - name: away
    bounds: {min: [5, 5, 5], max: [6, 6, 6]}
    tree:
      subtraction:
        - freeform: {base: {shape: sphere, radius: 1}}
        - freeform: {base: {shape: cylinder, radius: 0.5}}
  - name: apart
    tree:
      intersection:
        - freeform: {base: {shape: sphere, center: [-3, 0, 0], radius: 1}}
        - freeform: {base: {shape: sphere, center: [3, 0, 0], radius: 1}}
  - name: fine
    tree:
      intersection:
        - freeform: {base: {shape: plane, normal: [0, 1, 0]}}
        - freeform: {base: {shape: sphere, radius: 1}}
  - name: shaded
    material: {diffuse: -1}
    tree:
      union:
        - freeform: {base: {shape: plane, normal: [0, 1, 0]}}
        - freeform: {base: {shape: sphere, radius: 1}}
  - name: broken
    visible: false
    freeform:
      base: {shape: sphere, radius: -1}
  - name: unchecked
    tree:
      union:
        - object: broken
        - freeform: {base: {shape: plane, normal: [0, 1, 0]}}
