# The same free form at degree 2 (left) and degree 3 (right). With k = 2 the normal's derivative
# jumps at the edge of each perturbation and the highlight breaks there (seed Fig. 3–5); with
# k = 3 it runs smoothly across (Fig. 6–7).
format: 1
image: {width: 800, height: 400}
background: [0.02, 0.02, 0.03]
camera: {type: perspective, position: [0, 0, 6], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}
lights:
  - {type: directional, direction: [-0.3, -0.4, -1], color: [1, 1, 1], intensity: 1}
materials:
  glossy: {color: [0.8, 0.75, 0.2], ambient: 0.06, diffuse: 0.7, specular: 0.9, shininess: 40}
objects:
  - name: degree2
    material: glossy
    translate: [-1.25, 0, 0]
    freeform:
      base: {shape: ellipsoid, center: [0, 0, 0], radii: [1, 0.9, 0.8]}
      degree: 2
      perturbations:
        - {shape: sphere, center: [0.5, 0.45, 0.55], radius: 0.5, factor: 1.2}
        - {shape: sphere, center: [-0.45, -0.35, 0.6], radius: 0.35, factor: -0.8}
  - name: degree3
    material: glossy
    translate: [1.25, 0, 0]
    freeform:
      base: {shape: ellipsoid, center: [0, 0, 0], radii: [1, 0.9, 0.8]}
      degree: 3
      perturbations:
        - {shape: sphere, center: [0.5, 0.45, 0.55], radius: 0.5, factor: 1.2}
        - {shape: sphere, center: [-0.45, -0.35, 0.6], radius: 0.35, factor: -0.8}
