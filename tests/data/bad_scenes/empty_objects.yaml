format: 1
objects: []
