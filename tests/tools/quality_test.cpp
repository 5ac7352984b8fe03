// --quality presets, --tolerance and --method interval as the command line reads them: which
// settings result, which flag wins, and the messages of bad values.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tools/freemorph/cli.h"
#include "tools/freemorph/quality.h"

namespace fm::cli {
namespace {

const QualityPreset& Preset(const std::string& name) {
  for (const QualityPreset& p : kQualityPresets)
    if (name == p.name) return p;
  ADD_FAILURE() << "no preset " << name;
  return kQualityPresets.front();
}

RenderSettings Render(std::vector<std::string> flags) {
  flags.insert(flags.begin(), {"render", "scene.yaml"});
  return ParseCommandLine(flags).render.settings;
}

// The message of the UsageError the line gives, or "" when it parses.
std::string Refusal(const std::vector<std::string>& args) {
  try {
    ParseCommandLine(args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

void ExpectPreset(const RenderSettings& s, const QualityPreset& p) {
  EXPECT_EQ(s.trace.method, p.method);
  EXPECT_EQ(s.precision, p.precision);
  EXPECT_EQ(s.trace.march.steps, p.march.steps);
  EXPECT_EQ(s.trace.march.bisections, p.march.bisections);
  EXPECT_EQ(s.trace.interval.tolerance, p.interval.tolerance);
}

TEST(Quality, PresetsAreDraftDefaultExact) {
  ASSERT_EQ(kQualityPresets.size(), 3u);
  EXPECT_STREQ(kQualityPresets[0].name, "draft");
  EXPECT_STREQ(kQualityPresets[1].name, "default");
  EXPECT_STREQ(kQualityPresets[2].name, "exact");
  for (const QualityPreset& p : kQualityPresets) ExpectPreset(Render({"--quality", p.name}), p);
}

TEST(Quality, WithoutItTheLibraryDefaultsStay) {
  const RenderSettings s = Render({}), defaults;
  EXPECT_EQ(s.trace.method, defaults.trace.method);
  EXPECT_EQ(s.precision, defaults.precision);
  EXPECT_EQ(s.trace.march.steps, defaults.trace.march.steps);
  EXPECT_EQ(s.trace.interval.tolerance, defaults.trace.interval.tolerance);
}

TEST(Quality, ExplicitFlagsWinWhereverTheyStand) {
  for (const QualityPreset& p : kQualityPresets) {
    const std::vector<std::string> flags = {"--method",    "march",  "--steps",     "300",
                                            "--precision", "double", "--tolerance", "0.25"};
    std::vector<std::string> before = flags, after = {"--quality", p.name};
    before.insert(before.end(), {"--quality", p.name});
    after.insert(after.end(), flags.begin(), flags.end());
    for (const std::vector<std::string>& line : {before, after}) {
      const RenderSettings s = Render(line);
      EXPECT_EQ(s.trace.method, Method::March) << p.name;
      EXPECT_EQ(s.trace.march.steps, 300) << p.name;
      EXPECT_EQ(s.precision, Precision::Double) << p.name;
      EXPECT_EQ(s.trace.interval.tolerance, 0.25) << p.name;
      EXPECT_EQ(s.trace.march.bisections, p.march.bisections) << p.name;  // not given: the preset's
    }
  }
}

TEST(Quality, CheckAndSheetTakeItToo) {
  const QualityPreset& draft = Preset("draft");
  ExpectPreset(
      ParseCommandLine({"check", "c.yaml", "--against", "r.framemd5", "--quality", "draft"})
          .check.settings,
      draft);
  ExpectPreset(ParseCommandLine({"sheet", "c.yaml", "--quality=draft"}).sheet.settings, draft);
}

TEST(Quality, IntervalAndTolerance) {
  const RenderSettings s = Render({"--method", "interval", "--tolerance", "1e-3"});
  EXPECT_EQ(s.trace.method, Method::Interval);
  EXPECT_EQ(s.trace.interval.tolerance, 1e-3);
  EXPECT_EQ(Render({"--tolerance=0.999"}).trace.interval.tolerance, 0.999);
  EXPECT_EQ(Render({"--tolerance", "1e-300"}).trace.interval.tolerance, 1e-300);
}

TEST(Quality, BadValuesAreRefusedWithTheirFlag) {
  const std::string fraction = "' is not a number greater than 0 and less than 1";
  for (const char* bad :
       {"0", "1", "-0.1", "1.5", "abc", "1e-3x", "nan", "inf", "", " 0.1", "+0.1", "0x0.1"})
    EXPECT_EQ(Refusal({"render", "s.yaml", "--tolerance", bad}),
              std::string("--tolerance: '") + bad + fraction);
  EXPECT_EQ(Refusal({"render", "s.yaml", "--tolerance"}), "--tolerance needs a value");
  EXPECT_EQ(Refusal({"render", "s.yaml", "--quality", "fast"}),
            "--quality: 'fast' is not draft, default or exact");
  EXPECT_EQ(Refusal({"render", "s.yaml", "--method", "intervals"}),
            "--method: 'intervals' is not exact, march or interval");
  EXPECT_EQ(Refusal({"render", "s.yaml", "--precision", "half"}),
            "--precision: 'half' is not double or float");
  EXPECT_EQ(Refusal({"render", "s.yaml", "--quality", "draft", "--quality", "exact"}),
            "--quality given more than once");
}

TEST(Tradeoff, Options) {
  const Invocation plain = ParseCommandLine({"tradeoff", "clip.yaml"});
  EXPECT_EQ(plain.command, Command::Tradeoff);
  EXPECT_EQ(plain.scenePath, "clip.yaml");
  EXPECT_FALSE(plain.tradeoff.frame);
  EXPECT_EQ(plain.tradeoff.outDir, "");
  EXPECT_EQ(plain.tradeoff.repeat, 3);
  const Invocation inv =
      ParseCommandLine({"tradeoff", "clip.yaml", "--frame", "-4", "--out", "res", "--repeat", "5",
                        "--size", "32x18", "--threads", "2", "--tile", "8", "-q"});
  EXPECT_EQ(inv.tradeoff.frame, -4);
  EXPECT_EQ(inv.tradeoff.outDir, "res");
  EXPECT_EQ(inv.tradeoff.repeat, 5);
  EXPECT_EQ(inv.tradeoff.settings.width, 32);
  EXPECT_EQ(inv.tradeoff.settings.height, 18);
  EXPECT_EQ(inv.tradeoff.settings.threads, 2);
  EXPECT_EQ(inv.tradeoff.settings.tileSize, 8);
  EXPECT_TRUE(inv.tradeoff.quiet);
}

TEST(Tradeoff, RefusesWhatTheSweepDecides) {
  for (const char* flag : {"--method", "--precision", "--quality", "--steps", "--tolerance"})
    EXPECT_EQ(Refusal({"tradeoff", "clip.yaml", flag, "1"}),
              std::string("tradeoff: unknown option '") + flag + "'");
  EXPECT_EQ(Refusal({"tradeoff", "clip.yaml", "--repeat", "0"}),
            "--repeat: '0' is not an integer from 1 to 1000");
  EXPECT_EQ(Refusal({"tradeoff", "clip.yaml", "--out", ""}), "--out: the folder name is empty");
  EXPECT_EQ(Refusal({"tradeoff"}), "tradeoff: missing SCENE");
}

}  // namespace
}  // namespace fm::cli
