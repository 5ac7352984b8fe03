#pragma once
// MD5 of frames, as FFmpeg's framemd5 does it: one hash per frame of the bytes a viewer sees.
#include <cstddef>
#include <string>

#include "render_cpu/frame.h"

namespace fm {

// 32 lowercase hexadecimal digits.
std::string Md5Hex(const void* data, std::size_t size);

// Md5Hex of ToSrgb8(frame): the 8-bit sRGB RGB beauty, rows top to bottom, no padding.
std::string FrameMd5(const FrameBuffers& frame);

}  // namespace fm
