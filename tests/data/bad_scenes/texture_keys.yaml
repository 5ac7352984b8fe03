# Texture blocks with unknown keys, charts and field types, and values out of range.
format: 1
objects:
  - freeform: {base: {shape: sphere, radius: 1}}
    texture: {chart: spherical, colour: [1, 0, 0], spacing: 0}
  - freeform: {base: {shape: sphere, radius: 1}}
    texture: {chart: sphercal, repeat: [2, 0], axis: [0, 0, 0]}
  - freeform: {base: {shape: sphere, radius: 1}}
    texture:
      checker: {checks: -1, colors: [[1, 1, 1]]}
      fields:
        - {type: stick}
        - {type: swirl}
        - {type: twist, rate: 2, stiffness: 0.5}
        - {type: elastic, stiffness: 1.5, damping: -0.1}
        - {type: jitter, amplitude: -1, scale: 0, seed: 1.5}
        - {weight: 2}
