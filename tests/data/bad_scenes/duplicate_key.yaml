# yaml-cpp keeps both pairs of a repeated key; the loader reports the second.
format: 1
image: {width: 320, height: 240}
image: {width: 640, height: 480}
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
      perturbations:
        - {shape: sphere, radius: 0.5, radius: 0.6, factor: 1}
