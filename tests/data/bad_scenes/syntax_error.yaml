format: 1
objects:
  - freeform:
      base: [1, 2, 3
  - name: x
