# An orbiting camera around a perturbed object: the camera circles the 8-perturbation ellipsoid
# once in 240 frames (10 s at 24 fps) while always looking at it. The orbit is keyed every 30
# frames on the circle, with automatic bezier handles between the keys. This is the video
# benchmark's clip: 240 frames at 1280x720.
format: 1
image: {width: 1280, height: 720}
background: [0.02, 0.02, 0.03]
camera: {type: perspective, position: [0, 1.1, 4.3], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 36}
lights:
  - {type: directional, direction: [-0.5, -0.7, -1], color: [1, 0.96, 0.9], intensity: 1}
  - {type: directional, direction: [0.6, -0.3, 0.8], color: [0.4, 0.5, 0.8], intensity: 0.5}
objects:
  - name: blob
    material: {color: [0.2, 0.45, 0.8], ambient: 0.06, diffuse: 0.8, specular: 0.6, shininess: 64}
    freeform:
      base: {shape: ellipsoid, center: [0, 0, 0], radii: [1, 0.8, 0.6]}
      degree: 3
      perturbations:
        - {shape: sphere, center: [0.412, 0.595, 0.0], radius: 0.32, factor: 2.0}
        - {shape: sphere, center: [-0.489, 0.425, 0.269], radius: 0.427, factor: 2.0}
        - {shape: sphere, center: [0.069, 0.255, -0.471], radius: 0.415, factor: -3.0}
        - {shape: sphere, center: [0.513, 0.085, 0.402], radius: 0.338, factor: 2.0}
        - {shape: sphere, center: [-0.83, -0.085, -0.088], radius: 0.374, factor: 2.0}
        - {shape: sphere, center: [0.665, -0.255, -0.254], radius: 0.367, factor: -3.0}
        - {shape: sphere, center: [-0.172, -0.425, 0.384], radius: 0.398, factor: 2.0}
        - {shape: sphere, center: [-0.19, -0.595, -0.219], radius: 0.418, factor: 2.0}
timeline:
  fps: 24
  frames: [0, 239]
  tracks:
    - target: camera.position
      interpolation: bezier
      keys:
        - {frame: 0, value: [0.0000, 1.1, 4.3000]}
        - {frame: 30, value: [3.0406, 1.1, 3.0406]}
        - {frame: 60, value: [4.3000, 1.1, 0.0000]}
        - {frame: 90, value: [3.0406, 1.1, -3.0406]}
        - {frame: 120, value: [0.0000, 1.1, -4.3000]}
        - {frame: 150, value: [-3.0406, 1.1, -3.0406]}
        - {frame: 180, value: [-4.3000, 1.1, -0.0000]}
        - {frame: 210, value: [-3.0406, 1.1, 3.0406]}
        - {frame: 239, value: [-0.1126, 1.1, 4.2985]}
