# A quoted scalar is a string, even when its text is a number.
format: 1
image: {width: '640', height: 480}
objects:
  - freeform:
      base: {shape: sphere, radius: 1}
      perturbations:
        - {shape: sphere, center: [0.5, 0, 0], radius: 0.3, factor: "1.0"}
