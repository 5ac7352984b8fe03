# -(x² + y² + z²) - 1 is negative everywhere: nothing is solid. The written sphere
# x² + y² + z² - 1 is its outside in this format's convention, and unbounded.
format: 1
objects:
  - freeform:
      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, -1]
  - freeform:
      base: [1, 1, 1, 0, 0, 0, 0, 0, 0, -1]
