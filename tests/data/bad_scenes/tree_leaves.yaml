# A freeform leaf is checked as an object's free form is; a tree object's other keys as any
# object's; an object is a free form, a morph or a tree, one of them.
format: 1
objects:
  - name: leaf
    scale: 0
    material: {diffuse: -1}
    tree:
      union:
        - freeform:
            base: {shape: sphere, radius: -1}
            degree: 9
        - freeform: {base: {shape: sphere, raduis: 1}}
        - freeform:
            base: {shape: sphere, radius: 1}
            perturbations:
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
              - {shape: sphere, radius: 0.1, factor: 1}
  - name: both
    freeform: {base: {shape: sphere, radius: 1}}
    tree: {freeform: {base: {shape: sphere, radius: 1}}}
  - name: morph
    morph: {from: leaf, to: both}
    tree: {object: both}
  - name: huge
    scale: 1e300
    tree:
      union:
        - freeform: {base: {shape: sphere, radius: 1}}
        - freeform: {base: {shape: sphere, radius: 1}}
