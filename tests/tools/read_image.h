#pragma once
// Reads an image back through OpenImageIO for the tests: its spec, format and pixels (8-bit files
// as bytes, others as floats).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fm::test {

struct ReadBack {
  OIIO::ImageSpec spec;
  std::string format;
  std::vector<float> floats;
  std::vector<std::uint8_t> bytes;
};

inline ReadBack ReadImage(const std::filesystem::path& path) {
  ReadBack r;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    ADD_FAILURE() << "cannot open " << path << ": " << OIIO::geterror();
    return r;
  }
  r.spec = in->spec();
  r.format = in->format_name();
  const std::size_t values = std::size_t(r.spec.width) * r.spec.height * r.spec.nchannels;
  if (r.spec.format == OIIO::TypeDesc::UINT8) {
    r.bytes.resize(values);
    EXPECT_TRUE(in->read_image(0, 0, 0, r.spec.nchannels, OIIO::TypeDesc::UINT8, r.bytes.data()))
        << in->geterror();
  } else {
    r.floats.resize(values);
    EXPECT_TRUE(in->read_image(0, 0, 0, r.spec.nchannels, OIIO::TypeDesc::FLOAT, r.floats.data()))
        << in->geterror();
  }
  in->close();
  return r;
}

}  // namespace fm::test
