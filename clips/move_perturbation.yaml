# The seed's "move the perturbation over the base" (§7): one positive and one negative
# perturbation slide across an ellipsoid, so the bump and the dent travel over its surface and
# cross each other; their centres are keyed and eased.
format: 1
image: {width: 640, height: 360}
background: [0.02, 0.02, 0.03]
camera: {type: perspective, position: [0, 0.9, 4.2], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 36}
lights:
  - {type: directional, direction: [-0.5, -0.8, -1], color: [1, 0.97, 0.92], intensity: 1}
  - {type: point, position: [-3, 1, 2], color: [0.4, 0.5, 0.8], intensity: 6}
objects:
  - name: drop
    material: {color: [0.75, 0.35, 0.15], ambient: 0.06, diffuse: 0.8, specular: 0.6, shininess: 64}
    freeform:
      base: {shape: ellipsoid, center: [0, 0, 0], radii: [1.2, 0.8, 0.7]}
      degree: 3
      perturbations:
        - {name: bump, shape: sphere, center: [-1.0, 0.3, 0.4], radius: 0.45, factor: 2.5}
        - {name: dent, shape: sphere, center: [1.0, -0.2, 0.5], radius: 0.35, factor: -4}
timeline:
  fps: 24
  frames: [0, 95]
  tracks:
    - target: objects.drop.freeform.perturbations.bump.center
      interpolation: sine_in_out
      keys: [{frame: 0, value: [-1.0, 0.3, 0.4]}, {frame: 48, value: [1.0, 0.2, 0.4]}, {frame: 95, value: [-1.0, 0.3, 0.4]}]
    - target: objects.drop.freeform.perturbations.dent.center
      interpolation: sine_in_out
      keys: [{frame: 0, value: [1.0, -0.2, 0.5]}, {frame: 48, value: [-1.0, -0.1, 0.5]}, {frame: 95, value: [1.0, -0.2, 0.5]}]
