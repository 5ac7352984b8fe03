#pragma once
// An image file as a texture: read through OpenImageIO's texture system, decoded to linear RGB
// and MIP-mapped. texture_image.cpp is the renderer's one file that includes OpenImageIO; a build
// without image and video I/O (FM_ENABLE_IO=OFF) has texture_image_none.cpp instead, which
// refuses every image.
#include <string>

#include "core/mip_texture.h"

namespace fm {

// The image's first subimage, decoded to linear RGB (a grey image gives grey; channels beyond the
// third, alpha among them, are not colour). Throws IoError naming the file when it cannot be read.
MipTexture ReadTextureImage(const std::string& path);

}  // namespace fm
