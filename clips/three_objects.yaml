# Three free forms that interpenetrate, composited through the per-pixel depth buffer: the
# nearest hit wins, so each object's silhouette cuts the others where they cross.
format: 1
image: {width: 640, height: 480}
background: [0.03, 0.03, 0.04]
camera: {type: perspective, position: [0, 1.2, 5], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 40}
lights:
  - {type: directional, direction: [-0.4, -1, -0.8], color: [1, 1, 1], intensity: 0.9}
  - {type: point, position: [3, 2, 3], color: [1, 0.8, 0.6], intensity: 8}
objects:
  - name: red
    material: {color: [0.8, 0.15, 0.1], specular: 0.5, shininess: 40}
    translate: [-0.7, 0, 0]
    freeform:
      base: {shape: sphere, center: [0, 0, 0], radius: 0.9}
      perturbations:
        - {shape: sphere, center: [0, 0.8, 0], radius: 0.4, factor: 2}
  - name: green
    material: {color: [0.15, 0.7, 0.2], specular: 0.5, shininess: 40}
    translate: [0.7, 0, 0]
    rotate: [0, 0, 30]
    freeform:
      base: {shape: ellipsoid, center: [0, 0, 0], radii: [1.1, 0.6, 0.6]}
      perturbations:
        - {shape: ellipsoid, center: [0.8, 0, 0], radii: [0.5, 0.3, 0.3], factor: -3}
  - name: blue
    material: {color: [0.15, 0.3, 0.85], specular: 0.5, shininess: 40}
    translate: [0, -0.4, 0.5]
    freeform:
      base: {shape: ellipsoid, center: [0, 0, 0], radii: [0.5, 0.5, 1.2]}
      perturbations:
        - {shape: sphere, center: [0, 0.4, 0.6], radius: 0.3, factor: 4}
