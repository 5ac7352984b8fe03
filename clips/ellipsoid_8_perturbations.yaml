# An ellipsoid with 8 spherical perturbations (5 adding, 3 carving): the benchmark's mid-size case.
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
        - {shape: sphere, center: [0.412, 0.595, 0.0], radius: 0.32, factor: 2.0}
        - {shape: sphere, center: [-0.489, 0.425, 0.269], radius: 0.427, factor: 2.0}
        - {shape: sphere, center: [0.069, 0.255, -0.471], radius: 0.415, factor: -3.0}
        - {shape: sphere, center: [0.513, 0.085, 0.402], radius: 0.338, factor: 2.0}
        - {shape: sphere, center: [-0.83, -0.085, -0.088], radius: 0.374, factor: 2.0}
        - {shape: sphere, center: [0.665, -0.255, -0.254], radius: 0.367, factor: -3.0}
        - {shape: sphere, center: [-0.172, -0.425, 0.384], radius: 0.398, factor: 2.0}
        - {shape: sphere, center: [-0.19, -0.595, -0.219], radius: 0.418, factor: 2.0}
