// Whether an image file can be a texture: anim's one file that includes OpenImageIO.
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <string>

#include "anim/texturing.h"

namespace fm {

bool ImageReadable(const std::string& path, std::string& why) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    why = std::filesystem::exists(path, ec) ? "not a regular file" : "no such file";
    return false;
  }
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    why = OIIO::geterror();
    if (why.empty()) why = "not an image OpenImageIO can read";
    return false;
  }
  return true;
}

bool BuildReadsImages() { return true; }

}  // namespace fm
