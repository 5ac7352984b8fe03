// Every clip loads and renders, and its pixels match the golden fingerprint in
// tests/golden/clips.md5 (regenerate with scripts/update-goldens, see docs/TESTING.md).
#include <gtest/gtest.h>

#include <cstdlib>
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

// "clip frame WxH md5" per line; '#' starts a comment.
std::map<std::string, Golden> ReadGoldens() {
  std::map<std::string, Golden> goldens;
  std::ifstream in("tests/golden/clips.md5");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string clip, frame, size, md5;
    fields >> clip >> frame >> size >> md5;
    Golden g{};
    if (std::sscanf(size.c_str(), "%dx%d", &g.width, &g.height) != 2) continue;
    g.md5 = md5;
    goldens[clip + " frame " + frame] = g;
  }
  return goldens;
}

TEST(Clips, EveryClipLoadsAndRendersWithBothMethods) {
  ASSERT_GE(test::ClipFiles().size(), 10u);
  for (const test::ClipFrame& cf : test::ClipSampleFrames()) {
    const std::string clip = cf.Name();
    const SceneData& scene = cf.scene;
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

// With FM_UPDATE_GOLDENS=1 (scripts/update-goldens) the fingerprints are written instead of
// compared: the one way tests/golden/clips.md5 changes.
void WriteGoldens(const std::vector<test::ClipFrame>& frames) {
  const int width = 96, height = 72;
  std::ofstream out("tests/golden/clips.md5");
  out << "# clip frame size md5-of-8-bit-RGB: exact, double (scripts/update-goldens)\n";
  for (const test::ClipFrame& cf : frames) {
    RenderSettings s;
    s.width = width;
    s.height = height;
    out << cf.clip << " " << cf.frame << " " << width << "x" << height << " "
        << FrameMd5(RenderFrame(cf.scene, s)) << "\n";
  }
  ASSERT_TRUE(out.good());
}

TEST(Clips, PixelsMatchTheGoldenFingerprints) {
  const std::vector<test::ClipFrame> frames = test::ClipSampleFrames();
  if (const char* update = std::getenv("FM_UPDATE_GOLDENS"); update && std::string(update) == "1")
    WriteGoldens(frames);
  const auto goldens = ReadGoldens();
  for (const test::ClipFrame& cf : frames) {
    const auto it = goldens.find(cf.Name());
    ASSERT_NE(it, goldens.end()) << cf.Name() << " has no golden line; run scripts/update-goldens";
    RenderSettings s;
    s.width = it->second.width;
    s.height = it->second.height;
    EXPECT_EQ(FrameMd5(RenderFrame(cf.scene, s)), it->second.md5) << cf.Name();
  }
  EXPECT_EQ(goldens.size(), frames.size()) << "golden lines for frames no longer sampled";
}

}  // namespace
}  // namespace fm
