# Each side is allowed; their product is over 134217728 pixels.
format: 1
image: {width: 32768, height: 8192}
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
