# A tree is at most 31 levels deep below its root: this leaf is at level 32. Reported once, at the
# first node too deep.
format: 1
objects:
  - name: deep
    tree:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {transform: {translate: [0.1, 0, 0]}, of:
      {object: ball}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}}
  - name: ball
    visible: false
    freeform:
      base: {shape: sphere, radius: 1}
