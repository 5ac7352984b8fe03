# An ellipsoid with 32 spherical perturbations: the benchmark's large case.
format: 1
image: {width: 640, height: 480}
background: [0.02, 0.02, 0.03]
camera: {type: perspective, position: [0, 0.4, 4.2], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 38}
lights:
  - {type: directional, direction: [-0.5, -0.7, -1], color: [1, 0.96, 0.9], intensity: 1}
  - {type: point, position: [-3, 1, 2], color: [0.4, 0.5, 0.8], intensity: 6}
objects:
  - name: blob
    material: {color: [0.2, 0.45, 0.8], ambient: 0.06, diffuse: 0.8, specular: 0.6, shininess: 64}
    freeform:
      base: {shape: ellipsoid, center: [0, 0, 0], radii: [1, 0.8, 0.6]}
      degree: 3
      perturbations:
        - {shape: sphere, center: [0.211, 0.659, 0.0], radius: 0.295, factor: 2.0}
        - {shape: sphere, center: [-0.265, 0.616, 0.146], radius: 0.294, factor: 2.0}
        - {shape: sphere, center: [0.04, 0.574, -0.273], radius: 0.187, factor: -3.0}
        - {shape: sphere, center: [0.323, 0.531, 0.253], radius: 0.19, factor: 2.0}
        - {shape: sphere, center: [-0.582, 0.489, -0.062], radius: 0.28, factor: 2.0}
        - {shape: sphere, center: [0.541, 0.446, -0.207], radius: 0.268, factor: -3.0}
        - {shape: sphere, center: [-0.178, 0.404, 0.396], radius: 0.26, factor: 2.0}
        - {shape: sphere, center: [-0.332, 0.361, -0.383], radius: 0.217, factor: 2.0}
        - {shape: sphere, center: [0.705, 0.319, 0.155], radius: 0.253, factor: -3.0}
        - {shape: sphere, center: [-0.718, 0.276, 0.178], radius: 0.253, factor: 2.0}
        - {shape: sphere, center: [0.338, 0.234, -0.434], radius: 0.25, factor: 2.0}
        - {shape: sphere, center: [0.244, 0.191, 0.467], radius: 0.199, factor: -3.0}
        - {shape: sphere, center: [-0.718, 0.149, -0.25], radius: 0.232, factor: 2.0}
        - {shape: sphere, center: [0.82, 0.106, -0.108], radius: 0.227, factor: 2.0}
        - {shape: sphere, center: [-0.487, 0.064, 0.415], radius: 0.267, factor: -3.0}
        - {shape: sphere, center: [-0.109, 0.021, -0.506], radius: 0.299, factor: 2.0}
        - {shape: sphere, center: [0.65, -0.021, 0.329], radius: 0.294, factor: 2.0}
        - {shape: sphere, center: [-0.846, -0.064, 0.021], radius: 0.245, factor: -3.0}
        - {shape: sphere, center: [0.595, -0.106, -0.355], radius: 0.233, factor: 2.0}
        - {shape: sphere, center: [-0.038, -0.149, 0.497], radius: 0.212, factor: 2.0}
        - {shape: sphere, center: [-0.523, -0.191, -0.376], radius: 0.184, factor: -3.0}
        - {shape: sphere, center: [0.791, -0.234, 0.064], radius: 0.183, factor: 2.0}
        - {shape: sphere, center: [-0.638, -0.276, 0.266], radius: 0.236, factor: 2.0}
        - {shape: sphere, center: [0.165, -0.319, -0.44], radius: 0.218, factor: -3.0}
        - {shape: sphere, center: [0.358, -0.361, 0.375], radius: 0.226, factor: 2.0}
        - {shape: sphere, center: [-0.652, -0.404, -0.125], radius: 0.287, factor: 2.0}
        - {shape: sphere, center: [0.582, -0.446, -0.161], radius: 0.243, factor: -3.0}
        - {shape: sphere, center: [-0.228, -0.489, 0.327], radius: 0.247, factor: 2.0}
        - {shape: sphere, center: [-0.18, -0.531, -0.3], radius: 0.208, factor: 2.0}
        - {shape: sphere, center: [0.404, -0.574, 0.127], radius: 0.183, factor: -3.0}
        - {shape: sphere, center: [-0.347, -0.616, 0.055], radius: 0.219, factor: 2.0}
        - {shape: sphere, center: [0.114, -0.659, -0.106], radius: 0.196, factor: 2.0}
