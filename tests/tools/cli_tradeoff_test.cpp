// freemorph tradeoff end to end on a bundled clip at 32x18, and the exit statuses of the new
// flags (--quality, --tolerance, --method interval) on the built command.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/tools/cli_runner.h"
#include "tests/tools/read_image.h"
#include "tests/tools/temp_dir.h"
#include "tools/freemorph/setting_names.h"
#include "tools/freemorph/tradeoff.h"
#include "tools/freemorph/tradeoff_plot.h"

namespace fm {
namespace {

using test::Contains;
using test::Names;
using test::ReadText;
using test::Result;
using test::WriteText;

const std::string kClip = std::string(FM_SOURCE_DIR) + "/clips/default.yaml";

const char kGoodScene[] =
    "format: 1\n"
    "objects:\n"
    "  - freeform:\n"
    "      base: [-1, -1, -1, 0, 0, 0, 0, 0, 0, 1]\n";

class CliTradeoff : public test::CliRunner {
 protected:
  void SetUp() override {
    CliRunner::SetUp();
    WriteText(Work("good.yaml"), kGoodScene);
    WriteText(Work("bad.yaml"), "format: 1\nno_such_key: 3\n");
  }
};

std::vector<std::string> Split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  if (!line.empty() && line.back() == sep) cells.push_back("");
  return cells;
}

// The whole cell as a number, or NaN.
double Number(const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  return !cell.empty() && end == cell.c_str() + cell.size() ? v : NAN;
}

TEST_F(CliTradeoff, TinyRunWritesEveryRowTheTableAndThePlot) {
  const Result r = Run(
      {"tradeoff", kClip, "--size", "32x18", "--repeat", "1", "--out", "res", "--threads", "2"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote res/tradeoff.csv\nwrote res/tradeoff.md\nwrote res/tradeoff.png\n");
  EXPECT_TRUE(Contains(r.err, "[36/36] march float 512 steps 24 bisections: ")) << r.err;
  EXPECT_EQ(WorkNames("res"), (Names{"tradeoff.csv", "tradeoff.md", "tradeoff.png"}));

  std::stringstream csv(ReadText(Work("res/tradeoff.csv")));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "method,precision,steps,bisections,tolerance,ms_per_frame,wrong_pixel_share,"
            "depth_err_max,depth_err_p99,depth_err_mean,normal_err_max_deg,error,pareto");
  const std::vector<cli::TradeoffSetting> sweep = cli::TradeoffSweep(false);
  std::size_t rows = 0, front = 0;
  while (std::getline(csv, line)) {
    const std::vector<std::string> c = Split(line, ',');
    ASSERT_EQ(c.size(), 13u) << line;
    ASSERT_LT(rows, sweep.size()) << line;
    const cli::TradeoffSetting& s = sweep[rows++];
    EXPECT_EQ(c[0], cli::MethodName(s.method)) << line;
    EXPECT_EQ(c[1], cli::PrecisionName(s.precision)) << line;
    if (s.method == Method::March) {
      EXPECT_EQ(Number(c[2]), s.march.steps) << line;
      EXPECT_EQ(Number(c[3]), s.march.bisections) << line;
    } else {
      EXPECT_EQ(c[2] + c[3], "") << line;
    }
    if (s.method == Method::Interval)
      EXPECT_NEAR(Number(c[4]), s.interval.tolerance, 1e-6 * s.interval.tolerance) << line;
    else
      EXPECT_EQ(c[4], "") << line;
    for (int i = 5; i <= 11; ++i) EXPECT_GE(Number(c[std::size_t(i)]), 0.0) << i << ": " << line;
    EXPECT_GT(Number(c[5]), 0.0) << line;     // ms per frame
    EXPECT_LE(Number(c[6]), 1.0) << line;     // a share
    EXPECT_LE(Number(c[10]), 180.0) << line;  // an angle
    EXPECT_TRUE(c[12] == "0" || c[12] == "1") << line;
    front += c[12] == "1";
    if (rows == 1) {  // double exact: the reference itself
      EXPECT_EQ(line.substr(0, 16), "exact,double,,,,") << line;
      for (int i = 6; i <= 11; ++i) EXPECT_EQ(c[std::size_t(i)], "0") << i << ": " << line;
    }
  }
  EXPECT_EQ(rows, sweep.size());
  EXPECT_GE(front, 1u);

  const std::string md = ReadText(Work("res/tradeoff.md"));
  EXPECT_TRUE(Contains(md, "Reference: exact double.")) << md;
  EXPECT_TRUE(Contains(md, "| **yes** |")) << md;

  const test::ReadBack png = test::ReadImage(Work("res/tradeoff.png"));
  EXPECT_EQ(png.format, "png");
  EXPECT_EQ(png.spec.width, cli::kTradeoffPlotWidth);
  EXPECT_EQ(png.spec.height, cli::kTradeoffPlotHeight);
  EXPECT_EQ(png.spec.nchannels, 3);
}

TEST_F(CliTradeoff, FailuresHaveRendersStatusesAndWriteNothing) {
  EXPECT_EQ(Run({"tradeoff", "missing.yaml"}).code, 4);
  EXPECT_EQ(Run({"tradeoff", "bad.yaml"}).code, 3);
  const Result frame = Run({"tradeoff", "good.yaml", "--frame", "3"});
  EXPECT_EQ(frame.code, 2);
  EXPECT_TRUE(Contains(frame.err, "--frame 3: good.yaml has frames 0-0")) << frame.err;
  EXPECT_EQ(Run({"tradeoff", "good.yaml", "--repeat", "0"}).code, 2);
  EXPECT_EQ(Run({"tradeoff", "good.yaml", "--method", "exact"}).code, 2);
  WriteText(Work("blocked"), "a file, not a folder");
  const Result out = Run({"tradeoff", "good.yaml", "--size", "4x4", "--out", "blocked/res"});
  EXPECT_EQ(out.code, 4);
  EXPECT_TRUE(Contains(out.err, "blocked/res/tradeoff.csv")) << out.err;
  EXPECT_EQ(WorkNames(), (Names{"bad.yaml", "blocked", "good.yaml"}));
}

TEST_F(CliTradeoff, InterruptCancelsWithStatus130AndWritesNothing) {
  const pid_t pid = Spawn({"tradeoff", Work("good.yaml").string(), "-q", "--size", "2000x1500",
                           "--threads", "1", "--repeat", "1000", "--out", Work("res").string()});
  ASSERT_FALSE(HasFailure()) << "the command did not start";
  // The three files are claimed before the first render.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while ((!std::filesystem::is_directory(Work("res")) || WorkNames("res").size() < 3) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(WorkNames("res").size(), 3u) << "no temporary files appeared";
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(ReadText(dir / "stderr"), "freemorph: cancelled\n");
  EXPECT_EQ(WorkNames("res"), Names{});
}

TEST_F(CliTradeoff, DefaultOutputIsTheWorkingDirectory) {
  const Result r = Run({"tradeoff", "good.yaml", "--size", "4x3", "--repeat", "1", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(WorkNames(),
            (Names{"bad.yaml", "good.yaml", "tradeoff.csv", "tradeoff.md", "tradeoff.png"}));
}

TEST_F(CliTradeoff, NewRenderFlagsExitStatuses) {
  for (const std::vector<std::string>& extra :
       std::vector<std::vector<std::string>>{{"--tolerance", "0"},
                                             {"--tolerance", "1"},
                                             {"--tolerance", "x"},
                                             {"--quality", "best"},
                                             {"--method", "bisect"}}) {
    std::vector<std::string> args = {"render", "good.yaml", "-o", "x.png"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = Run(args);
    EXPECT_EQ(r.code, 2) << extra[0] << " " << extra[1];
    EXPECT_TRUE(Contains(r.err, "freemorph: " + extra[0] + ": '" + extra[1] + "' is not")) << r.err;
  }
  EXPECT_EQ(WorkNames(), (Names{"bad.yaml", "good.yaml"}));
  for (const std::vector<std::string>& ok :
       std::vector<std::vector<std::string>>{{"--method", "interval", "--tolerance", "1e-4"},
                                             {"--quality", "draft"},
                                             {"--quality", "default", "--method", "interval"},
                                             {"--quality", "exact"}}) {
    std::vector<std::string> args = {"render", "good.yaml", "--size", "8x6", "-o", "ok.png"};
    args.insert(args.end(), ok.begin(), ok.end());
    const Result r = Run(args);
    EXPECT_EQ(r.code, 0) << ok[0] << ": " << r.err;
  }
  const Result help = Run({"help", "tradeoff"});
  EXPECT_EQ(help.code, 0);
  EXPECT_TRUE(Contains(help.out, "usage: freemorph tradeoff SCENE")) << help.out;
  EXPECT_TRUE(Contains(Run({"render", "--help"}).out, "--quality Q"));
}

}  // namespace
}  // namespace fm
