// The clip reader's bad-input corpus: tests/data/bad_clips, each *.yaml beside the exact
// diagnostics it must give in *.expected, as tests/data/bad_scenes is for scenes.
//
// After a deliberate change of wording, rewrite the .expected files with
//   FM_UPDATE_EXPECTED=1 clip_corpus_test --gtest_filter='BadClips/*'
// run from the repository root, and review the difference before keeping it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "anim/scene_loader.h"

namespace fm {
namespace {

namespace fs = std::filesystem;

const char* kCorpus = "tests/data/bad_clips";

std::vector<std::string> CorpusFiles() {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(FM_SOURCE_DIR) / kCorpus))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> ReadLines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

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
  std::vector<std::string> actual;
  for (const Diagnostic& d : Diagnostics(Yaml())) actual.push_back(d.Format());
  ASSERT_FALSE(actual.empty()) << Yaml() << " loaded without error";
  if (const char* update = std::getenv("FM_UPDATE_EXPECTED"); update && *update == '1') {
    std::ofstream out(expectedPath);
    for (const std::string& line : actual) out << line << '\n';
  }
  ASSERT_TRUE(fs::exists(expectedPath)) << expectedPath << " is missing";
  EXPECT_EQ(actual, ReadLines(expectedPath));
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

INSTANTIATE_TEST_SUITE_P(BadClips, BadClip, ::testing::ValuesIn(CorpusFiles()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(BadClips, CorpusCoversEveryKindOfProblem) {
  const std::vector<std::string> files = CorpusFiles();
  for (const char* name : {"target_unknown",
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
                           "several_errors"})
    EXPECT_NE(std::find(files.begin(), files.end(), name), files.end()) << name;
  for (const std::string& f : files)
    EXPECT_TRUE(fs::exists(fs::path(FM_SOURCE_DIR) / kCorpus / (f + ".expected"))) << f;
}

}  // namespace
}  // namespace fm
