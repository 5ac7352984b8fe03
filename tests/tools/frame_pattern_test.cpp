#include "tools/io/frame_pattern.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/tools/temp_dir.h"

namespace fm {
namespace {

using test::TempDir;
using test::WriteText;

TEST(FramePath, EveryRunOfHashesIsTheZeroPaddedFrameNumber) {
  EXPECT_EQ(FramePath("out/frame.####.png", 12), "out/frame.0012.png");
  EXPECT_EQ(FramePath("out/frame.####.png", 0), "out/frame.0000.png");
  EXPECT_EQ(FramePath("f#.png", 7), "f7.png");
  EXPECT_EQ(FramePath("f##.png", 12345), "f12345.png");  // longer numbers are written whole
  EXPECT_EQ(FramePath("f####.png", -12), "f-012.png");   // as printf's %04d
  EXPECT_EQ(FramePath("a##/b###.exr", 5), "a05/b005.exr");
  EXPECT_EQ(FramePath("plain.png", 3), "plain.png");
  EXPECT_EQ(FramePath(std::string(20, '#'), 42), std::string(18, '0') + "42");
}

TEST(IsFramePattern, AnyHash) {
  EXPECT_TRUE(IsFramePattern("a.#.png"));
  EXPECT_FALSE(IsFramePattern("a.png"));
}

TEST(ExistingFrames, ListsExactlyTheNamesThePatternGives) {
  TempDir dir;
  for (const char* name : {"f.0003.png", "f.0001.png", "f.0010.png", "f.12345.png", "f.001.png",
                           "f.0002.exr", "g.0004.png", "f.0005.png.partial", ".f.partial-1-0.png"})
    WriteText(dir / name, "x");
  std::filesystem::create_directory(dir / "f.0007.png");  // a folder is not a frame
  EXPECT_EQ(ExistingFrames((dir / "f.####.png").string()), (std::vector<int>{1, 3, 10, 12345}));
  EXPECT_TRUE(ExistingFrames((dir / "none.####.png").string()).empty());
  EXPECT_TRUE(ExistingFrames((dir / "missing" / "f.####.png").string()).empty());
  EXPECT_THROW(ExistingFrames((dir / "d##" / "f.png").string()), ValueError);
}

}  // namespace
}  // namespace fm
