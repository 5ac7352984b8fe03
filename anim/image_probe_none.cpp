// A build without image and video I/O (FM_ENABLE_IO=OFF): no image can be a texture, so a clip
// that names one is refused at its key.
#include <string>

#include "anim/texturing.h"

namespace fm {

bool ImageReadable(const std::string&, std::string& why) {
  why = "this build reads no images (FM_ENABLE_IO=OFF)";
  return false;
}

bool BuildReadsImages() { return false; }

}  // namespace fm
