#include "tools/io/image_writer.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"

namespace fm {
namespace {

std::size_t PixelCount(const FrameBuffers& frame) {
  return std::size_t(frame.width) * std::size_t(frame.height);
}

void CheckFrame(const FrameBuffers& frame) {
  if (frame.width < 1 || frame.height < 1)
    throw ValueError("frame size " + std::to_string(frame.width) + "x" +
                     std::to_string(frame.height) + " has no pixels");
  const std::size_t pixels = PixelCount(frame);
  if (frame.rgba.size() != pixels * 4)
    throw ValueError("frame rgba buffer does not match its size");
  if (frame.HasDepth() && frame.depth.size() != pixels)
    throw ValueError("frame depth buffer does not match its size");
  if (frame.HasNormal() && frame.normal.size() != pixels * 3)
    throw ValueError("frame normal buffer does not match its size");
  if (frame.HasUv() && frame.uv.size() != pixels * 2)
    throw ValueError("frame uv buffer does not match its size");
}

// The one place an ImageOutput lives: create by format name, open the temporary path, write the
// whole image, close; every failure becomes an IoError naming the target.
void WriteWithOiio(const AtomicFile& file, const char* formatName, const OIIO::ImageSpec& spec,
                   OIIO::TypeDesc pixelType, const void* pixels) {
  const std::string target = file.Target().string();
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(formatName);
  if (!out) throw IoError(target, "no " + std::string(formatName) + " writer: " + OIIO::geterror());
  if (!out->open(file.TempPath().string(), spec)) throw IoError(target, out->geterror());
  if (!out->write_image(pixelType, pixels)) {
    const std::string message = out->geterror();
    out->close();
    throw IoError(target, message);
  }
  if (!out->close()) throw IoError(target, out->geterror());
}

// An 8-bit sRGB RGB spec. PNGs also say their pixels are square (a pHYs chunk of 1:1, unit
// unknown), so FFmpeg reads them with a sample aspect ratio of 1/1 rather than 0/1 (unknown)
// and `ffmpeg -i frame.%04d.png -f framemd5` gives framemd5.h's `#sar 0: 1/1` line.
OIIO::ImageSpec Srgb8Spec(int width, int height, const char* formatName) {
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  if (std::string(formatName) == "png") {
    spec.attribute("XResolution", 1.0f);
    spec.attribute("YResolution", 1.0f);
  }
  // OpenImageIO stamps TIFFs (and EXRs) with the time of writing unless told a date; an empty
  // one keeps the bytes of a frame the same from run to run.
  spec.attribute("DateTime", "");
  return spec;
}

void WriteSrgb8(const AtomicFile& file, const char* formatName, const FrameBuffers& frame) {
  CheckFrame(frame);
  const std::vector<std::uint8_t> rgb = ToSrgb8(frame);
  const OIIO::ImageSpec spec = Srgb8Spec(frame.width, frame.height, formatName);
  WriteWithOiio(file, formatName, spec, OIIO::TypeDesc::UINT8, rgb.data());
}

void WriteLinearExr(const AtomicFile& file, const FrameBuffers& frame, bool aovs) {
  CheckFrame(frame);
  const bool depth = aovs && frame.HasDepth();
  const bool normal = aovs && frame.HasNormal();
  std::vector<std::string> names = {"R", "G", "B", "A"};
  if (depth) names.push_back("Z");
  if (normal) names.insert(names.end(), {"N.X", "N.Y", "N.Z"});
  const bool uv = aovs && frame.HasUv();
  if (uv) names.insert(names.end(), {"U", "V"});
  const int channels = int(names.size());

  // Interleaved in the order of `names`; infinities pass through untouched. EXR colour is
  // premultiplied by alpha (the frame holds it straight), so a background with alpha 0
  // composites as nothing.
  const std::size_t pixels = PixelCount(frame);
  std::vector<float> data(pixels * std::size_t(channels));
  for (std::size_t p = 0; p < pixels; ++p) {
    float* px = &data[p * std::size_t(channels)];
    const float* rgba = &frame.rgba[p * 4];
    for (int c = 0; c < 3; ++c) px[c] = rgba[c] * rgba[3];
    px[3] = rgba[3];
    int c = 4;
    if (depth) px[c++] = frame.depth[p];
    if (normal) {
      std::copy_n(&frame.normal[p * 3], 3, px + c);
      c += 3;
    }
    if (uv) std::copy_n(&frame.uv[p * 2], 2, px + c);
  }

  OIIO::ImageSpec spec(frame.width, frame.height, channels, OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  spec.alpha_channel = 3;
  spec.z_channel = depth ? 4 : -1;
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute("compression", "zip");
  spec.attribute("DateTime", "");  // no capDate of the time of writing: see Srgb8Spec
  WriteWithOiio(file, "openexr", spec, OIIO::TypeDesc::FLOAT, data.data());
}

template <class Write>
void WriteAndCommit(const std::string& path, Write write) {
  AtomicFile file(path);
  write(file);
  file.Commit();
}

}  // namespace

ImageFormat BeautyFormatFor(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return char(std::tolower(ch)); });
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
  if (ext == ".tif" || ext == ".tiff") return ImageFormat::Tiff;
  if (ext == ".exr") return ImageFormat::Exr;
  throw ValueError(path + ": unknown image extension (use .png, .exr, .tif or .jpg)");
}

void WriteBeautyImage(const AtomicFile& file, const FrameBuffers& frame) {
  switch (BeautyFormatFor(file.Target().string())) {
    case ImageFormat::Png:
      return WriteSrgb8(file, "png", frame);
    case ImageFormat::Jpeg:
      return WriteSrgb8(file, "jpeg", frame);
    case ImageFormat::Tiff:
      return WriteSrgb8(file, "tiff", frame);
    case ImageFormat::Exr:
      return WriteLinearExr(file, frame, false);
  }
}

void WriteBeautyImage(const std::string& path, const FrameBuffers& frame) {
  BeautyFormatFor(path);  // refuse before creating anything
  WriteAndCommit(path, [&](const AtomicFile& file) { WriteBeautyImage(file, frame); });
}

void WriteBeautyPng(const AtomicFile& file, const FrameBuffers& frame) {
  WriteSrgb8(file, "png", frame);
}

void WriteRgb8Image(const AtomicFile& file, const Rgb8Image& image) {
  const std::string path = file.Target().string();
  const char* formatName = nullptr;
  switch (BeautyFormatFor(path)) {
    case ImageFormat::Png:
      formatName = "png";
      break;
    case ImageFormat::Jpeg:
      formatName = "jpeg";
      break;
    case ImageFormat::Tiff:
      formatName = "tiff";
      break;
    case ImageFormat::Exr:
      throw ValueError(path + ": an 8-bit picture is written as .png, .tif or .jpg, not .exr");
  }
  if (image.width < 1 || image.height < 1 ||
      image.rgb.size() != std::size_t(image.width) * std::size_t(image.height) * 3)
    throw ValueError(path + ": image buffer does not match its size");
  const OIIO::ImageSpec spec = Srgb8Spec(image.width, image.height, formatName);
  WriteWithOiio(file, formatName, spec, OIIO::TypeDesc::UINT8, image.rgb.data());
}

void WriteRgb8Image(const std::string& path, const Rgb8Image& image) {
  if (BeautyFormatFor(path) == ImageFormat::Exr)  // refuse before creating anything
    throw ValueError(path + ": an 8-bit picture is written as .png, .tif or .jpg, not .exr");
  WriteAndCommit(path, [&](const AtomicFile& file) { WriteRgb8Image(file, image); });
}

void WriteBeautyPng(const std::string& path, const FrameBuffers& frame) {
  WriteAndCommit(path, [&](const AtomicFile& file) { WriteBeautyPng(file, frame); });
}

void WriteAovExr(const AtomicFile& file, const FrameBuffers& frame) {
  WriteLinearExr(file, frame, true);
}

void WriteAovExr(const std::string& path, const FrameBuffers& frame) {
  WriteAndCommit(path, [&](const AtomicFile& file) { WriteAovExr(file, frame); });
}

}  // namespace fm
