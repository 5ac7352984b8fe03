// The framemd5 golden of an example clip: every frame of clips/mercury.yaml at 64x36 must match
// tests/golden/mercury.framemd5 (regenerated only by scripts/update-goldens), checked through
// `freemorph check`, whole and in two chunks.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace {

int Check(const std::string& frames) {
  std::string command = std::string("'") + FM_FREEMORPH_EXE +
                        "' check clips/mercury.yaml --against tests/golden/mercury.framemd5 "
                        "--quiet";
  if (!frames.empty()) command += " --frames " + frames;
  command += " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(GoldenFramemd5, MercuryMatchesWholeAndInChunks) {
  EXPECT_EQ(Check(""), 0);
  EXPECT_EQ(Check("0-35"), 0);
  EXPECT_EQ(Check("36-71"), 0);
}

TEST(GoldenFramemd5, ADifferentRenderIsAMismatch) {
  // Same frames with the march method at 6 steps: the fingerprint must notice (exit 5).
  const std::string command = std::string("'") + FM_FREEMORPH_EXE +
                              "' check clips/mercury.yaml --against tests/golden/mercury.framemd5"
                              " --method march --steps 6 --quiet >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 5);
}

}  // namespace
