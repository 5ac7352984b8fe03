#include "tools/io/library_versions.h"

#include <OpenImageIO/imageio.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/avutil.h>
}

namespace fm {
namespace {

// libav packs versions as major << 16 | minor << 8 | micro.
std::string AvVersion(unsigned version) {
  return std::to_string(AV_VERSION_MAJOR(version)) + "." +
         std::to_string(AV_VERSION_MINOR(version)) + "." +
         std::to_string(AV_VERSION_MICRO(version));
}

// OIIO packs versions as 10000 major + 100 minor + patch.
std::string OiioVersion(int version) {
  return std::to_string(version / 10000) + "." + std::to_string(version / 100 % 100) + "." +
         std::to_string(version % 100);
}

}  // namespace

std::string LibraryVersions() {
  return "OpenImageIO " + OiioVersion(OIIO::openimageio_version()) + ", libavcodec " +
         AvVersion(avcodec_version()) + ", libavformat " + AvVersion(avformat_version()) +
         ", libavutil " + AvVersion(avutil_version());
}

}  // namespace fm
