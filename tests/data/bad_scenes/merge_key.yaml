# Aliases repeat whole values; merge keys are not supported.
format: 1
materials:
  red: &red {color: [0.8, 0.1, 0.1]}
objects:
  - material: *red
    freeform:
      base: &ball {shape: sphere, radius: 1}
  - freeform:
      base: *ball
      perturbations:
        - <<: *ball
          factor: 1
