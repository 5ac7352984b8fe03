#include "tools/io/frame_hash.h"

#include <gtest/gtest.h>

#include <string>

#include "tools/io/library_versions.h"

namespace fm {
namespace {

TEST(Md5Hex, KnownDigests) {
  EXPECT_EQ(Md5Hex("", 0), "d41d8cd98f00b204e9800998ecf8427e");
  EXPECT_EQ(Md5Hex("abc", 3), "900150983cd24fb0d6963f7d28e17f72");
  const std::string fox = "The quick brown fox jumps over the lazy dog";
  EXPECT_EQ(Md5Hex(fox.data(), fox.size()), "9e107d9d372bb6826bd81d3542a419d6");
}

TEST(FrameMd5, HashesTheSrgb8BytesWithoutAlpha) {
  FrameBuffers black;
  black.width = black.height = 1;
  black.rgba = {0.0f, 0.0f, 0.0f, 1.0f};
  EXPECT_EQ(FrameMd5(black), "693e9af84d3dfcc71e640e005bdc5e2e");  // md5 of 00 00 00

  // Linear 1, 0, 0.5 encode to 255, 0, 188; alpha and the AOVs do not enter the hash.
  FrameBuffers px;
  px.width = px.height = 1;
  px.rgba = {1.0f, 0.0f, 0.5f, 0.25f};
  px.depth = {2.0f};
  EXPECT_EQ(FrameMd5(px), "e2bbf4c24efcd09f113f2786a56a0543");  // md5 of ff 00 bc
}

TEST(LibraryVersions, NamesEveryLibrary) {
  const std::string v = LibraryVersions();
  EXPECT_EQ(v.rfind("OpenImageIO 2.", 0), 0u) << v;
  EXPECT_NE(v.find(", libavcodec "), std::string::npos) << v;
  EXPECT_NE(v.find(", libavformat "), std::string::npos) << v;
  EXPECT_NE(v.find(", libavutil "), std::string::npos) << v;
}

}  // namespace
}  // namespace fm
