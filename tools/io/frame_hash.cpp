#include "tools/io/frame_hash.h"

#include <cstdint>
#include <vector>

extern "C" {
#include <libavutil/md5.h>
}

namespace fm {

std::string Md5Hex(const void* data, std::size_t size) {
  std::uint8_t digest[16];
  av_md5_sum(digest, static_cast<const std::uint8_t*>(data), size);
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex(32, '0');
  for (int i = 0; i < 16; ++i) {
    hex[2 * i] = kHex[digest[i] >> 4];
    hex[2 * i + 1] = kHex[digest[i] & 0xf];
  }
  return hex;
}

std::string FrameMd5(const FrameBuffers& frame) {
  const std::vector<std::uint8_t> rgb = ToSrgb8(frame);
  return Md5Hex(rgb.data(), rgb.size());
}

}  // namespace fm
