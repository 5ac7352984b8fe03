# A coefficient morph (MATH.md §4): three keyframed states of one free form, matched perturbation
# by perturbation by name and interpolated number by number, the seed's "smooth flow of the object
# from one state to another". Over 48 frames a bump travels round the body, a sprout grows out of
# its top and a carving perturbation bites into its front; the body turns a little meanwhile.
format: 1
image: {width: 640, height: 360}
background: [0.02, 0.02, 0.03]
camera: {type: perspective, position: [0, 0.7, 4.4], look_at: [0, 0.1, 0], up: [0, 1, 0], fov_y: 38}
lights:
  - {type: directional, direction: [-0.6, -0.8, -1], color: [1, 0.97, 0.92], intensity: 1}
  - {type: directional, direction: [1, 0.2, -0.3], color: [0.4, 0.5, 0.7], intensity: 0.4}
objects:
  - name: blob
    material: {color: [0.2, 0.45, 0.8], ambient: 0.08, diffuse: 0.8, specular: 0.5, shininess: 48}
    rotate: [0, -20, 0]
    freeform: &start
      base: {shape: ellipsoid, radii: [1, 0.8, 0.7]}
      degree: 3
      perturbations:
        - {name: traveller, shape: sphere, center: [0.95, 0, 0], radius: 0.45, factor: 3}
        - {name: sprout, shape: sphere, center: [0, 0.7, 0], radius: 0.3, factor: 0}
        - {name: bite, shape: sphere, center: [-0.45, 0.3, 0.55], radius: 0.35, factor: 0}
timeline:
  fps: 24
  frames: [0, 47]
  tracks:
    # The whole free form, keyed as three states; bezier with automatic clamped handles eases
    # into and out of each state without overshooting it.
    - target: objects.blob.freeform
      interpolation: bezier
      keys:
        - {frame: 0, value: *start}
        - frame: 24
          value:
            base: {shape: ellipsoid, radii: [1.1, 0.75, 0.7]}
            degree: 3
            perturbations:
              - {name: traveller, shape: sphere, center: [0.15, -0.3, 0.7], radius: 0.5, factor: 3}
              - {name: sprout, shape: sphere, center: [0, 0.8, 0], radius: 0.4, factor: 2.5}
              - {name: bite, shape: sphere, center: [-0.45, 0.3, 0.55], radius: 0.4, factor: -1.5}
        - frame: 47
          value:
            base: {shape: ellipsoid, radii: [1, 0.8, 0.7]}
            degree: 3
            perturbations:
              - {name: traveller, shape: sphere, center: [-0.95, 0, 0], radius: 0.45, factor: 3}
              - {name: sprout, shape: sphere, center: [0.1, 0.85, 0], radius: 0.45, factor: 4}
              - {name: bite, shape: sphere, center: [-0.4, 0.3, 0.55], radius: 0.45, factor: -3.5}
    - target: objects.blob.rotate
      interpolation: sine_in_out
      keys: [{frame: 0, value: [0, -20, 0]}, {frame: 47, value: [0, 25, 0]}]
