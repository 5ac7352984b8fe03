#include "render_cpu/texture_image.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>
#include <OpenImageIO/texture.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/color.h"
#include "core/error.h"
#include "core/fm_base.h"

namespace fm {
namespace {

// How a file's stored values map to linear RGB, decided once per texture from its header.
struct Decoding {
  enum class Kind { Linear, Srgb, Gamma } kind = Kind::Linear;
  double gamma = 1.0;

  // sRGB clamps to [0, 1]; a power law goes on beyond 1 (float data) and gives 0 below 0.
  double operator()(double x) const {
    switch (kind) {
      case Kind::Srgb:
        return SrgbToLinear(x);
      case Kind::Gamma:
        return x > 0.0 ? std::pow(x, gamma) : 0.0;
      case Kind::Linear:
        break;
    }
    return x;
  }
};

// The file's colour space as OpenImageIO reports it ("sRGB", "Gamma2.2", "linear", ...); when it
// names none we know, integer data is taken as sRGB (what 8-bit images hold) and float data as
// linear.
Decoding DecodingOf(const OIIO::ImageSpec& spec) {
  const std::string space = spec.get_string_attribute("oiio:ColorSpace");
  using OIIO::Strutil::istarts_with;
  if (OIIO::Strutil::iequals(space, "sRGB")) return {Decoding::Kind::Srgb};
  for (const char* prefix : {"GammaCorrected", "Gamma"}) {
    if (istarts_with(space, prefix)) {
      const double g = OIIO::Strutil::stof(space.substr(std::string(prefix).size()));
      if (g > 0.0 && IsFinite(g)) return {Decoding::Kind::Gamma, g};
    }
  }
  if (istarts_with(space, "lin") || OIIO::Strutil::icontains(space, "linear")) return {};
  return spec.format.is_floating_point() ? Decoding{} : Decoding{Decoding::Kind::Srgb};
}

// The process's texture system: images are read through it (its file formats and its cache).
// Created on first use with fixed attributes; left for the process's exit to release.
OIIO::TextureSystem& Textures() {
  static OIIO::TextureSystem* const system = [] {
    OIIO::TextureSystem* ts = OIIO::TextureSystem::create(/*shared=*/false);
    ts->attribute("unassociatedalpha", 1);  // colour as stored, not multiplied by alpha
    ts->attribute("max_memory_MB", 512.0f);
    return ts;
  }();
  return *system;
}

std::string TrimmedError(std::string message, const char* fallback) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  return message.empty() ? fallback : message;
}

}  // namespace

MipTexture ReadTextureImage(const std::string& path) {
  OIIO::TextureSystem& ts = Textures();
  const OIIO::ustring name(path);
  ts.invalidate(name, /*force=*/true);  // read afresh: the file is new or has changed
  OIIO::TextureSystem::TextureHandle* handle = ts.get_texture_handle(name);
  const OIIO::ImageSpec* spec = handle && ts.good(handle) ? ts.imagespec(handle) : nullptr;
  if (!spec) throw IoError(path, TrimmedError(ts.geterror(), "cannot be read as a texture"));
  if (spec->depth > 1) throw IoError(path, "is a volume image, not a 2D texture");
  const int width = spec->width, height = spec->height, channels = spec->nchannels;
  if (width <= 0 || height <= 0 || channels <= 0) throw IoError(path, "holds no texels");
  std::vector<float> texels(std::size_t(width) * std::size_t(height) * std::size_t(channels));
  OIIO::TextureOpt opt;
  if (!ts.get_texels(handle, nullptr, opt, 0, spec->x, spec->x + width, spec->y, spec->y + height,
                     spec->z, spec->z + 1, 0, channels, OIIO::TypeDesc::FLOAT, texels.data()))
    throw IoError(path, TrimmedError(ts.geterror(), "its texels cannot be read"));
  const Decoding decode = DecodingOf(*spec);
  const int green = channels >= 3 ? 1 : 0, blue = channels >= 3 ? 2 : 0;
  std::vector<float> rgb(std::size_t(width) * std::size_t(height) * 3);
  for (std::size_t k = 0; k < rgb.size() / 3; ++k) {
    const float* texel = &texels[k * std::size_t(channels)];
    rgb[3 * k + 0] = float(decode(texel[0]));
    rgb[3 * k + 1] = float(decode(texel[green]));
    rgb[3 * k + 2] = float(decode(texel[blue]));
  }
  return MipTexture(width, height, std::move(rgb));
}

}  // namespace fm
