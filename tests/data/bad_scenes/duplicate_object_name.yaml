# Names are unique, default names included.
format: 1
objects:
  - name: drop
    freeform: {base: {shape: sphere, radius: 1}}
  - name: drop
    freeform: {base: {shape: sphere, radius: 1}}
  - name: object3
    freeform: {base: {shape: sphere, radius: 1}}
  - freeform: {base: {shape: sphere, radius: 1}}
  - name: ''
    freeform: {base: {shape: sphere, radius: 1}}
