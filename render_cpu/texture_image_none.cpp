// A build without image and video I/O (FM_ENABLE_IO=OFF): no image can be a texture.
#include "core/error.h"
#include "render_cpu/texture_image.h"

namespace fm {

MipTexture ReadTextureImage(const std::string& path) {
  throw IoError(path, "cannot be read: this build has no image I/O (FM_ENABLE_IO=OFF)");
}

}  // namespace fm
