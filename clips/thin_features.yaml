# A scene built to break marching. A unit sphere is hollowed out by a perturbation of radius
# 0.998 with factor -1e7, leaving a shell about 0.0024 thick; beside it floats a droplet of
# radius about 0.015, a perturbation of an empty region. Both are far thinner than the steps of
# `march` (128 samples over a span of about 2.6: 0.02 apart), which steps over most of the shell
# and the droplet. `exact` and `interval` find them on every pixel (docs/METHODS.md).
format: 1
image: {width: 640, height: 360}
background: [0.02, 0.02, 0.03]
camera: {type: perspective, position: [0, 0.3, 4], look_at: [0.25, 0, 0], up: [0, 1, 0], fov_y: 38}
lights:
  - {type: directional, direction: [-0.5, -0.7, -1], color: [1, 0.97, 0.92], intensity: 1}
  - {type: directional, direction: [1, 0.3, -0.4], color: [0.4, 0.5, 0.7], intensity: 0.4}
objects:
  - name: shell
    material: {color: [0.85, 0.75, 0.3], ambient: 0.08, diffuse: 0.8, specular: 0.5, shininess: 48}
    freeform:
      base: {shape: sphere, center: [0, 0, 0], radius: 1}
      degree: 3
      perturbations:
        - {name: hollow, shape: sphere, center: [0, 0, 0], radius: 0.998, factor: -1.0e7}
        # F is about -0.85 there: 10·Q³ exceeds it where Q > 0.44, within 0.015 of the centre.
        - {name: droplet, shape: sphere, center: [1.3, 0.4, 0], radius: 0.02, factor: 10}
