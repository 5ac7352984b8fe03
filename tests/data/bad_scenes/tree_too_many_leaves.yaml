# A tree has at most 128 leaves (an object leaf counts each time it is used); this one has 129.
format: 1
objects:
  - name: many
    tree:
      union: [
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}, {object: ball},
        {object: ball}, {object: ball}, {object: ball}, {object: ball}
      ]
  - name: ball
    visible: false
    freeform:
      base: {shape: sphere, radius: 1}
