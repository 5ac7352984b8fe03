# The mercury droplet of mercury.yaml with a texture carried on its surface (MATH.md §7): the
# samples are seeded on the single drop at frame 0, stick to the five beads as they split off,
# tear where the necks break and crowd back together where the beads merge again. Every bead keeps
# the part of the texture it took with it; nothing is averaged across the torn necks.
format: 1
image: {width: 640, height: 360}
background: [0.015, 0.015, 0.02]
camera: {type: perspective, position: [0, 2.2, 3.6], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}
lights:
  - {type: directional, direction: [-0.5, -1, -0.6], color: [1, 1, 1], intensity: 0.9}
  - {type: point, position: [2, 3, 2], color: [1, 0.95, 0.9], intensity: 10}
  - {type: directional, direction: [0.8, -0.2, 0.5], color: [0.5, 0.6, 0.8], intensity: 0.4}
objects:
  - name: mercury
    material: {color: [0.72, 0.74, 0.78], ambient: 0.12, diffuse: 0.75, specular: 0.6, shininess: 120}
    texture:
      chart: spherical
      axis: [0, 1, 0]
      repeat: [2, 1]
      image: textures/gradient_checker.png
      spacing: 0.03
      fields: [{type: stick}]
    freeform:
      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 0.5]
      degree: 3
      perturbations:
        - {name: a, shape: sphere, center: [0.3, 0, 0], radius: 0.55, factor: 1.5}
        - {name: b, shape: sphere, center: [0.093, 0, 0.285], radius: 0.55, factor: 1.5}
        - {name: c, shape: sphere, center: [-0.243, 0, 0.176], radius: 0.55, factor: 1.5}
        - {name: d, shape: sphere, center: [-0.243, 0, -0.176], radius: 0.55, factor: 1.5}
        - {name: e, shape: sphere, center: [0.093, 0, -0.285], radius: 0.55, factor: 1.5}
timeline:
  fps: 24
  frames: [0, 71]
  tracks:
    # q0 of the base: a sphere of radius 0.71 at rest, nothing at all (negative everywhere) at the
    # split.
    - target: objects.mercury.freeform.base[9]
      interpolation: sine_in_out
      keys: [{frame: 0, value: 0.5}, {frame: 36, value: -0.3}, {frame: 71, value: 0.5}]
    # Each bead strengthens as it leaves, so that it survives on its own.
    - target: objects.mercury.freeform.perturbations.a.factor
      interpolation: sine_in_out
      keys: [{frame: 0, value: 1.5}, {frame: 36, value: 5}, {frame: 71, value: 1.5}]
    - target: objects.mercury.freeform.perturbations.b.factor
      interpolation: sine_in_out
      keys: [{frame: 0, value: 1.5}, {frame: 36, value: 4.5}, {frame: 71, value: 1.5}]
    - target: objects.mercury.freeform.perturbations.c.factor
      interpolation: sine_in_out
      keys: [{frame: 0, value: 1.5}, {frame: 36, value: 5.5}, {frame: 71, value: 1.5}]
    - target: objects.mercury.freeform.perturbations.d.factor
      interpolation: sine_in_out
      keys: [{frame: 0, value: 1.5}, {frame: 36, value: 4.5}, {frame: 71, value: 1.5}]
    - target: objects.mercury.freeform.perturbations.e.factor
      interpolation: sine_in_out
      keys: [{frame: 0, value: 1.5}, {frame: 36, value: 5}, {frame: 71, value: 1.5}]
    # Outwards to a ring of radius 1.15, each bead a little off the plane, then back.
    - target: objects.mercury.freeform.perturbations.a.center
      interpolation: bezier
      keys: [{frame: 0, value: [0.3, 0, 0]}, {frame: 36, value: [1.15, 0.05, 0]}, {frame: 71, value: [0.3, 0, 0]}]
    - target: objects.mercury.freeform.perturbations.b.center
      interpolation: bezier
      keys: [{frame: 0, value: [0.093, 0, 0.285]}, {frame: 36, value: [0.355, -0.05, 1.094]}, {frame: 71, value: [0.093, 0, 0.285]}]
    - target: objects.mercury.freeform.perturbations.c.center
      interpolation: bezier
      keys: [{frame: 0, value: [-0.243, 0, 0.176]}, {frame: 36, value: [-0.93, 0.08, 0.676]}, {frame: 71, value: [-0.243, 0, 0.176]}]
    - target: objects.mercury.freeform.perturbations.d.center
      interpolation: bezier
      keys: [{frame: 0, value: [-0.243, 0, -0.176]}, {frame: 36, value: [-0.93, -0.04, -0.676]}, {frame: 71, value: [-0.243, 0, -0.176]}]
    - target: objects.mercury.freeform.perturbations.e.center
      interpolation: bezier
      keys: [{frame: 0, value: [0.093, 0, -0.285]}, {frame: 36, value: [0.355, 0.03, -1.094]}, {frame: 71, value: [0.093, 0, -0.285]}]
    - target: objects.mercury.rotate
      keys: [{frame: 0, value: [0, 0, 0]}, {frame: 71, value: [0, 72, 0]}]
