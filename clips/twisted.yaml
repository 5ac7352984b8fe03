# A twisted textured free form: three ridges on a tall ellipsoid turn about its axis by an angle
# that grows with their height, and a twist field turns the texture with them at the same rate,
# 1.2 degrees per frame per unit of height (MATH.md §7).
format: 1
image: {width: 360, height: 480}
background: [0.02, 0.025, 0.03]
camera: {type: perspective, position: [0, 0.4, 5], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}
lights:
  - {type: directional, direction: [-0.5, -0.4, -1], color: [1, 1, 1], intensity: 0.9}
  - {type: point, position: [2, 2, 3], color: [1, 0.95, 0.9], intensity: 6}
objects:
  - name: column
    material: {color: [1, 1, 1], ambient: 0.12, diffuse: 0.8, specular: 0.3, shininess: 60}
    freeform:
      base: {shape: ellipsoid, radii: [0.55, 1.45, 0.55]}
      perturbations:
        - {name: low, shape: ellipsoid, center: [0.45, -0.8, 0], radii: [0.3, 0.35, 0.3], factor: 4}
        - {name: mid, shape: ellipsoid, center: [0.45, 0, 0], radii: [0.3, 0.35, 0.3], factor: 4}
        - {name: high, shape: ellipsoid, center: [0.45, 0.8, 0], radii: [0.3, 0.35, 0.3], factor: 4}
    texture:
      chart: spherical
      axis: [0, 1, 0]
      center: [0, 0, 0]
      repeat: [3, 2]
      image: textures/gradient_checker.png
      spacing: 0.035
      fields: [{type: twist, axis: [0, 1, 0], center: [0, 0, 0], rate: 1.2}]
timeline:
  fps: 24
  frames: [0, 47]
  tracks:
    # Each ridge turns by 1.2 degrees × its height per frame: 47 frames × 1.2 × 0.8 = 45.12.
    - target: objects.column.freeform.perturbations.low.rotate
      interpolation: linear
      keys: [{frame: 0, value: [0, 0, 0]}, {frame: 47, value: [0, -45.12, 0]}]
    - target: objects.column.freeform.perturbations.high.rotate
      interpolation: linear
      keys: [{frame: 0, value: [0, 0, 0]}, {frame: 47, value: [0, 45.12, 0]}]
