# A base chart needs a sphere, ellipsoid or cylinder base; trees and morphs carry no texture; a
# spacing too fine for the object's box.
format: 1
objects:
  - name: a
    freeform: {base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]}
    texture: {chart: base}
  - name: b
    freeform: {base: {shape: ellipsoid, radii: [1, 2, 1]}}
    texture: {chart: base, axis: [0, 1, 0]}
  - tree: {union: [{object: a}, {object: b}]}
    texture: {chart: planar}
  - morph: {from: a, to: b, s: 0.5}
    texture: {chart: planar}
  - freeform: {base: {shape: sphere, radius: 1}}
    texture: {spacing: 0.001}
