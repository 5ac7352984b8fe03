# A function morph (MATH.md §4): M = (1 - s) F_A + s F_B between two free forms that share
# nothing, a sphere-like drop of two perturbations and a long four-lobed ellipsoid, both hidden;
# only their blend is drawn. s eases from 0 (exactly A) to 1 (exactly B) over 48 frames.
format: 1
image: {width: 640, height: 360}
background: [0.02, 0.02, 0.03]
camera: {type: perspective, position: [0, 0.8, 4.6], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}
lights:
  - {type: directional, direction: [-0.6, -0.8, -1], color: [1, 0.97, 0.92], intensity: 1}
  - {type: point, position: [3, 2, 3], color: [0.6, 0.7, 1], intensity: 6}
objects:
  - name: drop
    visible: false
    material: {color: [0.8, 0.25, 0.15], specular: 0.5, shininess: 40}
    freeform:
      base: {shape: sphere, radius: 0.9}
      perturbations:
        - {shape: sphere, center: [0, 0.85, 0], radius: 0.35, factor: 2}
        - {shape: sphere, center: [0.5, -0.3, 0.6], radius: 0.3, factor: -3}
  - name: star
    visible: false
    material: {color: [0.2, 0.6, 0.35], specular: 0.6, shininess: 60}
    rotate: [0, 0, 15]
    freeform:
      base: {shape: ellipsoid, radii: [1.3, 0.45, 0.5]}
      degree: 4
      perturbations:
        - {shape: sphere, center: [1.2, 0, 0], radius: 0.4, factor: 3}
        - {shape: sphere, center: [-1.2, 0, 0], radius: 0.4, factor: 3}
        - {shape: ellipsoid, center: [0, 0.5, 0], radii: [0.3, 0.65, 0.3], factor: 8}
        - {shape: ellipsoid, center: [0, -0.5, 0], radii: [0.3, 0.65, 0.3], factor: 8}
  - name: morph
    morph: {from: drop, to: star, s: 0}
timeline:
  fps: 24
  frames: [0, 47]
  tracks:
    - target: objects.morph.morph.s
      interpolation: sine_in_out
      keys: [{frame: 0, value: 0}, {frame: 47, value: 1}]
