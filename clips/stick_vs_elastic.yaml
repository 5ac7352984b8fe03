# The same deformation twice: a bump slides over a squashing ellipsoid and back. On the left the
# texture sticks to the base and the bump; on the right it is elastic, a damped spring towards the
# sticking rest positions, so it lags behind the motion and settles after it (MATH.md §7).
format: 1
image: {width: 640, height: 320}
background: [0.03, 0.03, 0.04]
camera: {type: perspective, position: [0, 0.6, 5.2], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 36}
lights:
  - {type: directional, direction: [-0.4, -0.6, -1], color: [1, 1, 1], intensity: 0.9}
  - {type: directional, direction: [0.7, -0.2, -0.4], color: [0.6, 0.7, 0.9], intensity: 0.35}
objects:
  - name: stick
    translate: [-1.15, 0, 0]
    material: {color: [1, 1, 1], ambient: 0.15, diffuse: 0.8, specular: 0.25, shininess: 40}
    freeform:
      base: {shape: ellipsoid, radii: [0.85, 0.85, 0.85]}
      perturbations:
        - {name: bump, shape: sphere, center: [-0.7, 0.2, 0.6], radius: 0.45, factor: 6}
    texture:
      chart: spherical
      axis: [0, 1, 0]
      center: [0, 0, 0]
      repeat: [4, 2]
      checker: {checks: 4, colors: [[0.9, 0.85, 0.7], [0.15, 0.3, 0.6]]}
      spacing: 0.035
      fields: [{type: stick}]
  - name: elastic
    translate: [1.15, 0, 0]
    material: {color: [1, 1, 1], ambient: 0.15, diffuse: 0.8, specular: 0.25, shininess: 40}
    freeform:
      base: {shape: ellipsoid, radii: [0.85, 0.85, 0.85]}
      perturbations:
        - {name: bump, shape: sphere, center: [-0.7, 0.2, 0.6], radius: 0.45, factor: 6}
    texture:
      chart: spherical
      axis: [0, 1, 0]
      center: [0, 0, 0]
      repeat: [4, 2]
      checker: {checks: 4, colors: [[0.9, 0.85, 0.7], [0.15, 0.3, 0.6]]}
      spacing: 0.035
      fields: [{type: elastic, stiffness: 0.08, damping: 0.2}]
timeline:
  fps: 24
  frames: [0, 59]
  tracks:
    - target: objects.stick.freeform.perturbations.bump.center
      interpolation: sine_in_out
      keys: [{frame: 0, value: [-0.7, 0.2, 0.6]}, {frame: 24, value: [0.7, 0.2, 0.6]}, {frame: 40, value: [-0.2, 0.2, 0.8]}]
    - target: objects.elastic.freeform.perturbations.bump.center
      interpolation: sine_in_out
      keys: [{frame: 0, value: [-0.7, 0.2, 0.6]}, {frame: 24, value: [0.7, 0.2, 0.6]}, {frame: 40, value: [-0.2, 0.2, 0.8]}]
    - target: objects.stick.freeform.base.radii
      interpolation: sine_in_out
      keys: [{frame: 0, value: [0.85, 0.85, 0.85]}, {frame: 20, value: [1.0, 0.6, 0.85]}, {frame: 40, value: [0.85, 0.85, 0.85]}]
    - target: objects.elastic.freeform.base.radii
      interpolation: sine_in_out
      keys: [{frame: 0, value: [0.85, 0.85, 0.85]}, {frame: 20, value: [1.0, 0.6, 0.85]}, {frame: 40, value: [0.85, 0.85, 0.85]}]
