# An image texture that cannot be read, and one that is not an image: each names the file.
format: 1
objects:
  - freeform: {base: {shape: sphere, radius: 1}}
    texture: {image: no_such_texture.png}
  - freeform: {base: {shape: sphere, radius: 1}}
    texture: {image: texture_image.yaml}
  - freeform: {base: {shape: sphere, radius: 1}}
    texture: {image: earth.png, checker: {checks: 4}}
