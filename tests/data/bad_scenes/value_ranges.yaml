# Colours, intensities and material weights are >= 0; background_alpha is in [0, 1].
format: 1
background: [0, -1, 0]
background_alpha: 1.5
lights:
  - {type: point, position: [0, 4, 0], color: [1, 1, -1], intensity: -2}
materials:
  dark: {color: [-0.1, 0, 0], ambient: -0.1, diffuse: -0.8, specular: -0.4, shininess: -1}
objects:
  - material: dark
    freeform:
      base: {shape: sphere, radius: 1}
