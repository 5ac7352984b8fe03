# The seed's Fig. 2: an ellipsoid (radii 1, 0.8, 0.6) deformed by one positive and one negative
# perturbation, written as raw coefficients in the seed's order
# (qxx, qyy, qzz, qxy, qxz, qyz, qx, qy, qz, q0).
format: 1
image: {width: 640, height: 480}
background: [0.02, 0.02, 0.03]
camera: {type: perspective, position: [0.6, 0.9, 4], look_at: [0.2, 0, 0], up: [0, 1, 0], fov_y: 40}
lights:
  - {type: directional, direction: [-0.6, -0.8, -1], color: [1, 0.97, 0.92], intensity: 1}
  - {type: directional, direction: [1, 0.2, -0.3], color: [0.4, 0.5, 0.7], intensity: 0.4}
objects:
  - name: drop
    material: {color: [0.75, 0.2, 0.15], ambient: 0.08, diffuse: 0.8, specular: 0.5, shininess: 48}
    freeform:
      base: [-1, -1.5625, -2.777778, 0, 0, 0, 0, 0, 0, 1]
      degree: 3
      perturbations:
        # 1 - 4|p - (0.8, 0, 0)|²: a sphere of radius 0.5 at (0.8, 0, 0), adding material.
        - {quadric: [-4, -4, -4, 0, 0, 0, 6.4, 0, 0, -1.56], factor: 3.0}
        # 1 - 6.25|p - (-0.3, 0.35, 0.45)|²: radius 0.4, carving a dent.
        - {quadric: [-6.25, -6.25, -6.25, 0, 0, 0, -3.75, 4.375, 5.625, -1.59375], factor: -4.0}
