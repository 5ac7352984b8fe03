#pragma once
// Still images from a rendered frame. The beauty goes out as 8-bit sRGB (the exact bytes of
// ToSrgb8) or, in EXR, as linear float RGBA; the AOVs as one float EXR.
//
// Each writer comes in two forms: into an AtomicFile the caller commits (to write several files
// that appear together or not at all), and by path, committed on success. Either way a failed
// write leaves any existing file at the target untouched. Missing parent directories are created.
#include <string>

#include "render_cpu/frame.h"
#include "tools/io/atomic_file.h"
#include "tools/io/rgb8_image.h"

namespace fm {

enum class ImageFormat { Png, Jpeg, Tiff, Exr };

// By the path's extension, any case: .png, .jpg/.jpeg, .tif/.tiff (8-bit sRGB RGB) or .exr (linear
// float RGBA). Throws ValueError for any other.
ImageFormat BeautyFormatFor(const std::string& path);

// The format BeautyFormatFor(file.Target()) names. Throws ValueError for an unknown extension or a
// frame whose buffers do not match its size, IoError when the library cannot write.
void WriteBeautyImage(const AtomicFile& file, const FrameBuffers& frame);
void WriteBeautyImage(const std::string& path, const FrameBuffers& frame);

// PNG whatever the extension: 8-bit RGB, exactly ToSrgb8(frame).
void WriteBeautyPng(const AtomicFile& file, const FrameBuffers& frame);
void WriteBeautyPng(const std::string& path, const FrameBuffers& frame);

// EXR whatever the extension, float channels R, G, B, A (linear, as rendered), then Z if
// frame.HasDepth() (ray distance, +inf where nothing was hit) and N.X, N.Y, N.Z if
// frame.HasNormal() (unit world normal, 0 where nothing was hit), and U, V if frame.HasUv() (the
// texture coordinates of textured objects, 0 elsewhere).
void WriteAovExr(const AtomicFile& file, const FrameBuffers& frame);
void WriteAovExr(const std::string& path, const FrameBuffers& frame);

// An 8-bit RGB picture (a contact sheet, a difference image) as PNG, TIFF or JPEG by extension.
// Throws ValueError for another extension (EXR included) or an image whose buffer does not match
// its size, IoError when the library cannot write.
void WriteRgb8Image(const AtomicFile& file, const Rgb8Image& image);
void WriteRgb8Image(const std::string& path, const Rgb8Image& image);

}  // namespace fm
