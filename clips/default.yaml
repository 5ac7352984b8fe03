# freemorph's default clip: a droplet-like free form, an ellipsoid shaped by six perturbations.
format: 1
image: {width: 960, height: 540}
background: [0.015, 0.018, 0.025]
camera: {type: perspective, position: [0.3, 0.8, 4.4], look_at: [0, -0.05, 0], up: [0, 1, 0], fov_y: 34}
lights:
  - {type: directional, direction: [-0.6, -0.8, -0.9], color: [1, 0.95, 0.88], intensity: 1}
  - {type: point, position: [-3, 0.5, 2.5], color: [0.35, 0.5, 0.9], intensity: 7}
objects:
  - name: droplet
    material: {color: [0.85, 0.45, 0.12], ambient: 0.05, diffuse: 0.75, specular: 0.7, shininess: 80}
    freeform:
      base: {shape: ellipsoid, center: [0, 0, 0], radii: [1.1, 0.75, 0.7]}
      degree: 3
      perturbations:
        - {shape: sphere, center: [0.95, 0.15, 0.1], radius: 0.55, factor: 2.5}
        - {shape: sphere, center: [-0.9, 0.35, 0.0], radius: 0.45, factor: 3}
        - {shape: ellipsoid, center: [0, 0.75, 0.2], radii: [0.6, 0.3, 0.4], factor: 2}
        - {shape: sphere, center: [0.2, 0.1, 0.75], radius: 0.35, factor: -4}
        - {shape: sphere, center: [-0.35, -0.45, 0.55], radius: 0.3, factor: -3}
        - {shape: ellipsoid, center: [0, -0.7, 0], radii: [0.8, 0.3, 0.5], factor: 1.5}
