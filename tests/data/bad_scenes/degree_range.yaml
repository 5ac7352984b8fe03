# The degree is an integer in 1..8.
format: 1
objects:
  - freeform: {base: {shape: sphere, radius: 1}, degree: 0}
  - freeform: {base: {shape: sphere, radius: 1}, degree: 9}
  - freeform: {base: {shape: sphere, radius: 1}, degree: 2.5}
  - freeform: {base: {shape: sphere, radius: 1}, degree: -3}
