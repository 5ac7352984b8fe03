# Only finite numbers: no YAML infinities or NaNs, nothing that overflows a double.
format: 1
background: [.nan, .inf, -.inf]
objects:
  - translate: [1e999, -1e999, 1e-999]
    freeform:
      base: {shape: sphere, radius: .NaN}
      perturbations:
        - {shape: sphere, radius: 0.5, factor: inf}
