// The clip reader's bad-input corpus: tests/data/bad_clips, each *.yaml beside the exact
// diagnostics it must give in *.expected, as tests/data/bad_scenes is for scenes.
//
// After a deliberate change of wording, rewrite the .expected files with
//   FM_UPDATE_EXPECTED=1 clip_corpus_test --gtest_filter='BadClips/*'
// run from the repository root, and review the difference before keeping it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "anim/scene_loader.h"
#include "diagnostic_corpus.h"

namespace fm {
namespace {

namespace fs = std::filesystem;

const char* kCorpus = "tests/data/bad_clips";

std::vector<Diagnostic> Diagnostics(const std::string& path) {
  try {
    LoadClipFile(path);
  } catch (const ConfigError& e) {
    return e.Diagnostics();
  }
  return {};
}

class BadClip : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { fs::current_path(FM_SOURCE_DIR); }
  std::string Yaml() const { return std::string(kCorpus) + "/" + GetParam() + ".yaml"; }
};

TEST_P(BadClip, GivesExactlyTheExpectedDiagnostics) {
  const std::string expectedPath = std::string(kCorpus) + "/" + GetParam() + ".expected";
  test::ExpectExactDiagnostics(Yaml(), expectedPath, test::FormatAll(Diagnostics(Yaml())));
}

TEST_P(BadClip, ReportsInFileOrderWithPositions) {
  const std::vector<Diagnostic> d = Diagnostics(Yaml());
  for (std::size_t i = 1; i < d.size(); ++i)
    EXPECT_LE(std::pair(d[i - 1].where.line, d[i - 1].where.column),
              std::pair(d[i].where.line, d[i].where.column));
  for (const Diagnostic& one : d) {
    EXPECT_EQ(one.where.file, Yaml());
    EXPECT_GE(one.where.line, 1);
    EXPECT_GE(one.where.column, 1);
    EXPECT_FALSE(one.key.empty()) << one.message;
  }
}

TEST_P(BadClip, TheSceneReaderRefusesItToo) {
  // A scene file with a bad timeline is a bad scene file: LoadSceneFile reads the timeline too.
  EXPECT_THROW(LoadSceneFile(Yaml()), ConfigError);
}

INSTANTIATE_TEST_SUITE_P(BadClips, BadClip, ::testing::ValuesIn(test::CorpusFiles(kCorpus)),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(BadClips, CorpusCoversEveryKindOfProblem) {
  test::ExpectCorpusCovers(kCorpus, {"target_unknown",
                                     "keys_out_of_order",
                                     "frames_reversed",
                                     "frames_malformed",
                                     "frames_missing",
                                     "frames_count",
                                     "fps_zero",
                                     "fps_negative",
                                     "fps_malformed",
                                     "fps_zero_denominator",
                                     "fps_text",
                                     "bezier_handles",
                                     "interpolation_unknown",
                                     "value_shape",
                                     "integer_interpolated",
                                     "morph_unknown_object",
                                     "state_mismatch",
                                     "track_overlap",
                                     "key_value_rules",
                                     "timeline_structure",
                                     "objects_new_keys",
                                     "several_errors"});
}

}  // namespace
}  // namespace fm
