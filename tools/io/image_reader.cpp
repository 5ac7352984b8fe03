#include "tools/io/image_reader.h"

#include <OpenImageIO/imageio.h>

#include <memory>

#include "core/error.h"

namespace fm {

Rgb8Image ReadRgb8Image(const std::string& path) {
  // Colour as stored: OIIO would otherwise multiply a PNG's colour by its alpha on reading.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
  if (!in) throw IoError(path, OIIO::geterror());
  const OIIO::ImageSpec spec = in->spec();
  if (spec.format.is_floating_point())
    throw IoError(path, std::string("is a floating-point ") + in->format_name() +
                            " image; only 8- and 16-bit images (PNG, TIFF, JPEG) are read as "
                            "frames");
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1) throw IoError(path, "has no pixels");
  const int channels = spec.nchannels >= 3 ? 3 : 1;
  Rgb8Image image(spec.width, spec.height);
  if (channels == 3) {
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, image.rgb.data()))
      throw IoError(path, in->geterror());
  } else {
    std::vector<std::uint8_t> grey(std::size_t(spec.width) * std::size_t(spec.height));
    if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT8, grey.data()))
      throw IoError(path, in->geterror());
    for (std::size_t p = 0; p < grey.size(); ++p)
      image.rgb[3 * p] = image.rgb[3 * p + 1] = image.rgb[3 * p + 2] = grey[p];
  }
  in->close();
  return image;
}

}  // namespace fm
