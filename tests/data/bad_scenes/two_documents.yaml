format: 1
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
---
format: 1
