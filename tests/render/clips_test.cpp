// Every clip loads and renders, and its pixels match the golden fingerprint in
// tests/golden/clips.md5 (regenerate with scripts/update-goldens, see docs/TESTING.md).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "render_cpu/renderer.h"
#include "render_test_util.h"
#include "tools/io/frame_hash.h"

namespace fm {
namespace {

struct Golden {
  int width, height;
  std::string md5;
};

std::map<std::string, Golden> ReadGoldens() {
  std::map<std::string, Golden> goldens;
  std::ifstream in("tests/golden/clips.md5");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string clip, size, md5;
    fields >> clip >> size >> md5;
    Golden g{};
    if (std::sscanf(size.c_str(), "%dx%d", &g.width, &g.height) != 2) continue;
    g.md5 = md5;
    goldens[clip] = g;
  }
  return goldens;
}

TEST(Clips, EveryClipLoadsAndRendersWithBothMethods) {
  const std::vector<std::string> clips = test::ClipFiles();
  ASSERT_GE(clips.size(), 7u);
  for (const std::string& clip : clips) {
    const SceneData scene = test::LoadClip(clip);
    for (Method method : {Method::Exact, Method::March}) {
      RenderSettings s;
      s.trace.method = method;
      s.width = 48;
      s.height = 32;
      const FrameBuffers f = RenderFrame(scene, s);
      std::size_t hits = 0;
      for (std::size_t p = 3; p < f.rgba.size(); p += 4) hits += f.rgba[p] > 0.5f;
      EXPECT_GT(hits, 0u) << clip << " shows nothing";
    }
  }
}

TEST(Clips, PixelsMatchTheGoldenFingerprints) {
  const auto goldens = ReadGoldens();
  const std::vector<std::string> clips = test::ClipFiles();
  for (const std::string& clip : clips) {
    const auto it = goldens.find(clip);
    ASSERT_NE(it, goldens.end()) << clip << " has no golden line; run scripts/update-goldens";
    RenderSettings s;
    s.width = it->second.width;
    s.height = it->second.height;
    EXPECT_EQ(FrameMd5(RenderFrame(test::LoadClip(clip), s)), it->second.md5) << clip;
  }
  EXPECT_EQ(goldens.size(), clips.size()) << "golden lines for clips that no longer exist";
}

}  // namespace
}  // namespace fm
