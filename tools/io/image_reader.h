#pragma once
// Reads existing frames back: the inputs of `freemorph encode`, the reference frames of
// `freemorph check`, and frames that `--skip-existing` keeps but must hash again.
#include <string>

#include "tools/io/rgb8_image.h"

namespace fm {

// An 8-bit image (PNG, TIFF, JPEG, ...) as RGB: a grey image is repeated in R, G and B; alpha
// and any channel after the third are dropped, the colour kept as stored (not multiplied by
// alpha); 16-bit files are rounded to 8 bits. PNG and TIFF written by image_writer.h give back
// exactly the bytes written. Throws IoError naming `path` with OpenImageIO's message when the
// file cannot be read, and for float images (EXR, HDR), whose 8-bit form would be a guess.
Rgb8Image ReadRgb8Image(const std::string& path);

}  // namespace fm
