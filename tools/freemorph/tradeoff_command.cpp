// freemorph tradeoff: every method and setting on one frame, timed and measured against a
// reference render, written as a CSV, a markdown table and a plot.
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "anim/texturing.h"
#include "core/error.h"
#include "tools/freemorph/clip_frames.h"
#include "tools/freemorph/commands.h"
#include "tools/freemorph/setting_names.h"
#include "tools/freemorph/tradeoff.h"
#include "tools/freemorph/tradeoff_plot.h"
#include "tools/io/atomic_file.h"
#include "tools/io/image_writer.h"

namespace fm::cli {
namespace {

const char* const kCsvName = "tradeoff.csv";
const char* const kMarkdownName = "tradeoff.md";
const char* const kPlotName = "tradeoff.png";

void WriteText(const AtomicFile& file, const std::string& text) {
  std::ofstream out(file.TempPath(), std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw IoError(file.Target().string(), std::strerror(errno));
}

}  // namespace

void RunTradeoff(const std::string& scenePath, const TradeoffOptions& options,
                 const RunContext& run) {
  const Clip clip = LoadClip(scenePath);
  const FrameRange range = clip.Frames();
  const int frame = options.frame.value_or(range.first);
  if (frame < range.first || frame > range.last)
    throw UsageError("--frame " + std::to_string(frame) + ": " + scenePath + " has frames " +
                     std::to_string(range.first) + "-" + std::to_string(range.last));
  ClipTextures textures(clip, options.settings.threads);
  const SceneData scene = TexturedSceneAt(clip, textures, frame);
  const bool hasTrees = !scene.trees.empty();

  RenderSettings base = options.settings;
  RenderSize(clip, base, base.width, base.height);
  base.depth = base.normal = true;

  // Claimed before the first render, so an unwritable folder fails at once.
  const std::filesystem::path dir = options.outDir;
  const std::set<std::string> names = {kCsvName, kMarkdownName, kPlotName};
  RemoveStaleTempFiles(dir, [&](const std::string& n) { return names.contains(n); });
  AtomicFile csvFile(dir / kCsvName), markdownFile(dir / kMarkdownName), plotFile(dir / kPlotName);

  const auto render = [&](const TradeoffSetting& t) {
    RenderSettings s = base;
    s.trace.method = t.method;
    s.trace.march = t.march;
    s.trace.interval = t.interval;
    s.precision = t.precision;
    RenderControl control;
    control.cancel = &run.cancel;
    return RenderFrame(scene, s, control);
  };
  const TradeoffSetting referenceSetting = TradeoffReference(hasTrees);
  const FrameBuffers reference = render(referenceSetting);
  const double meanDepth = MeanHitDepth(reference);

  const std::vector<TradeoffSetting> sweep = TradeoffSweep(hasTrees);
  std::vector<TradeoffRow> rows;
  std::vector<TradeoffPoint> points;
  for (const TradeoffSetting& setting : sweep) {
    TradeoffRow row;
    row.setting = setting;
    // The untimed render gives the buffers to measure and warms the caches for the timed ones.
    row.accuracy = CompareWithReference(render(setting), reference);
    row.error = CombinedError(row.accuracy, meanDepth);
    std::vector<double> ms;
    for (int r = 0; r < options.repeat; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      render(setting);
      const auto t1 = std::chrono::steady_clock::now();
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    row.msPerFrame = Median(ms);
    rows.push_back(row);
    points.push_back({row.msPerFrame, row.error});
    if (!options.quiet)
      run.err << "[" << rows.size() << "/" << sweep.size() << "] " << SettingText(setting) << ": "
              << FormatNumber("%.2f", row.msPerFrame) << " ms/frame, error "
              << FormatNumber("%.3g", row.error) << "\n"
              << std::flush;
  }
  const std::vector<bool> front = ParetoFront(points);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].pareto = front[i];

  const std::string sceneName = std::filesystem::path(scenePath).filename().string();
  const unsigned threads =
      base.threads > 0 ? unsigned(base.threads) : std::max(1u, std::thread::hardware_concurrency());
  const std::string size = std::to_string(base.width) + "x" + std::to_string(base.height);
  const std::string caption =
      "Speed–accuracy trade of `" + sceneName + "`, frame " + std::to_string(frame) + " at " +
      size + ", " + std::to_string(threads) + (threads == 1 ? " thread" : " threads") +
      ", the median of " + std::to_string(options.repeat) + " timed renders per setting. " +
      "Reference: " + SettingText(referenceSetting) +
      ". error = wrong_pixel_share + depth_err_mean / " + FormatNumber("%.4g", meanDepth) +
      " (the reference's mean hit depth); **yes**: on the Pareto front, where no other setting "
      "is both faster and more accurate.";
  WriteText(csvFile, TradeoffCsv(rows));
  WriteText(markdownFile, TradeoffMarkdown(rows, caption));
  WriteRgb8Image(plotFile, DrawTradeoffPlot(rows, "Speed-accuracy trade: " + sceneName + " frame " +
                                                      std::to_string(frame) + ", " + size));
  for (AtomicFile* file : {&csvFile, &markdownFile, &plotFile}) {
    file->Commit();
    if (!options.quiet) run.out << "wrote " << file->Target().string() << "\n" << std::flush;
  }
}

}  // namespace fm::cli
