# The seed's rendering set-up (§5): an orthographic projection along the z axis onto the XY
# plane, one ray per pixel. Z is then the distance from the image plane.
format: 1
image: {width: 512, height: 512}
background: [0.0, 0.0, 0.0]
camera: {type: orthographic, position: [0, 0, 3], look_at: [0, 0, 0], up: [0, 1, 0], height: 2.6}
lights:
  - {type: directional, direction: [0, 0, -1], color: [1, 1, 1], intensity: 1}
objects:
  - name: drop
    material: {color: [0.7, 0.7, 0.72], specular: 0.4, shininess: 30}
    freeform:
      base: [-1, -1.5625, -2.777778, 0, 0, 0, 0, 0, 0, 1]
      degree: 3
      perturbations:
        - {quadric: [-4, -4, -4, 0, 0, 0, 6.4, 0, 0, -1.56], factor: 3.0}
        - {quadric: [-6.25, -6.25, -6.25, 0, 0, 0, -3.75, 4.375, 5.625, -1.59375], factor: -4.0}
