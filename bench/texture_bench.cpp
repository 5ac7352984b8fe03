// What texturing costs a frame: renders one frame of a clip with its textures and again with
// them removed (`scene.textured.clear()`), the two alternately, and prints the median RenderFrame
// time of each, what texturing adds as a share of the untextured time (the median over the
// pairs, and their range), the texture pass (ApplyTextures) alone, the
// textured pixel count, and a hash of the textured frame's RGBA and of the pass's UV (equal
// hashes: the same bits). RenderFrame is timed as a video frame gets it, with no AOV.
// Then, on one thread, the lookups' own share: UvLookup::BuildForPixels over the textured pixels'
// bounds and UvLookup::AtPixel for every textured pixel of a lookup just built (what the pass
// asks first, and how many it settles; the build's median taken out), and UvLookup::Build over
// each textured object's whole mesh and UvLookup::At for every textured pixel (what the pass asks
// about the rest).
// Usage: texture_bench [--size WxH] [--threads N] [--repeat N] [--frame F] [CLIP]
// CLIP defaults to clips/textured_mercury.yaml, the frame to the clip's first, the size to the
// clip's own. Each configuration is run once to warm up (the first also reads the image
// textures), then N times.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "anim/texturing.h"
#include "bench/bench_args.h"
#include "core/camera.h"
#include "core/error.h"
#include "core/texture_lookup.h"
#include "render_cpu/renderer.h"
#include "render_cpu/texture_pass.h"

namespace {

struct Options {
  int width = 0, height = 0, repeat = 5, threads = 0;  // 0 × 0: the clip's own size
  bool frameGiven = false;
  int frame = 0;
  std::string clip = "clips/textured_mercury.yaml";
};

int Usage() {
  std::fprintf(stderr,
               "usage: texture_bench [--size WxH] [--threads N] [--repeat N] [--frame F] [CLIP]\n");
  return 2;
}

using fm::bench::ElapsedMs;
using fm::bench::MedianMs;

// FNV-1a over the bytes of the buffers.
std::uint64_t Hash(const std::vector<float>& a, const std::vector<float>& b) {
  return fm::bench::Fnv1a(b.data(), b.size() * sizeof(float),
                          fm::bench::Fnv1a(a.data(), a.size() * sizeof(float)));
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  std::vector<std::string> clips;
  const std::vector<fm::bench::Flag> flags = {
      fm::bench::SizeFlag(opt.width, opt.height), fm::bench::IntFlag("--repeat", opt.repeat, 1),
      fm::bench::IntFlag("--threads", opt.threads, 0),
      {"--frame", true, [&](const char* v) {
         opt.frameGiven = true;
         return fm::bench::ReadInt(v, opt.frame, -(1 << 30));
       }}};
  if (!fm::bench::ReadArgs(argc, argv, flags, &clips) || clips.size() > 1) return Usage();
  if (!clips.empty()) opt.clip = clips[0];

  try {
    const fm::Clip clip = fm::LoadClipFile(opt.clip);
    const int frame = opt.frameGiven ? opt.frame : clip.Frames().first;
    fm::ClipTextures textures(clip, opt.threads);
    const auto tAdvance0 = std::chrono::steady_clock::now();
    const fm::SceneData textured = fm::TexturedSceneAt(clip, textures, frame);
    const double advanceMs = std::chrono::duration<double, std::milli>(
                                 std::chrono::steady_clock::now() - tAdvance0)
                                 .count();
    if (textured.textured.empty()) {
      std::fprintf(stderr, "%s: no textured object at frame %d\n", opt.clip.c_str(), frame);
      return 3;
    }
    fm::SceneData bare = textured;
    bare.textured.clear();

    fm::RenderSettings settings;
    settings.threads = opt.threads;
    settings.width = opt.width;
    settings.height = opt.height;

    // Textured and untextured renders alternate, so that a machine growing slower or faster
    // meanwhile affects both alike; what texturing adds is the median over the pairs.
    fm::FrameBuffers result;
    std::vector<double> texturedRuns, bareRuns, addedRuns;
    for (int r = 0; r <= opt.repeat; ++r) {
      const double t = ElapsedMs([&] { result = fm::RenderFrame(textured, settings); });
      const double b = ElapsedMs([&] { (void)fm::RenderFrame(bare, settings); });
      if (r == 0) continue;  // the warm-up pair
      texturedRuns.push_back(t);
      bareRuns.push_back(b);
      addedRuns.push_back((t - b) / b);
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    const double texturedMs = median(texturedRuns), bareMs = median(bareRuns);
    const double addedShare = median(addedRuns);
    // The geometry buffers ApplyTextures takes (a device render's way to the pass): their cost.
    fm::RenderSettings withBuffers = settings;
    withBuffers.depth = withBuffers.normal = withBuffers.object = true;
    const double buffersMs =
        MedianMs(opt.repeat, [&] { (void)fm::RenderFrame(bare, withBuffers); });

    // The pass alone, on the geometry buffers of the textured render.
    const fm::SceneData sized = fm::SizedScene(textured, settings);
    const fm::FrameBuffers geometry = fm::RenderFrame(textured, withBuffers);
    fm::FrameBuffers scratch;
    const double passMs = MedianMs(opt.repeat, [&] {
      scratch = geometry;
      fm::ApplyTextures(sized, scratch, opt.threads);
    });
    // Copying the buffers is not the pass's work: take it out.
    const double copyMs = MedianMs(opt.repeat, [&] { scratch = geometry; });
    scratch = geometry;
    fm::ApplyTextures(sized, scratch, opt.threads);  // the frame's U, V, for the hash

    const std::vector<char> isTextured = fm::TexturedObjects(textured);
    std::size_t texturedPixels = 0, hitPixels = 0;
    for (const int object : geometry.object) {
      hitPixels += object >= 0;
      texturedPixels += object >= 0 && object < int(isTextured.size()) && isTextured[std::size_t(object)];
    }
    std::size_t samples = 0;
    for (const fm::TexturedObject& t : textured.textured) samples += t.mesh.positions.size();

    // The lookups' share, on one thread: building a UvLookup of each textured object's whole mesh,
    // or for its pixels, and asking it about every textured pixel's hit point.
    std::vector<std::pair<fm::Vec3<double>, fm::Vec3<double>>> queries;
    std::vector<int> queryObject;
    std::vector<std::pair<int, int>> queryPixel;
    int lo[2] = {geometry.width, geometry.height}, hi[2] = {-1, -1};
    for (int j = 0; j < geometry.height; ++j)
      for (int i = 0; i < geometry.width; ++i) {
        const std::size_t idx = std::size_t(j) * std::size_t(geometry.width) + std::size_t(i);
        const int object = geometry.object[idx];
        if (object < 0 || object >= int(isTextured.size()) || !isTextured[std::size_t(object)])
          continue;
        const fm::Ray<double> ray = fm::CameraRay(sized.camera, i, j);
        const float* n = &geometry.normal[idx * 3];
        queries.push_back({ray.origin + double(geometry.depth[idx]) * ray.direction,
                           glm::normalize(fm::Vec3<double>(n[0], n[1], n[2]))});
        queryObject.push_back(object);
        queryPixel.push_back({i, j});
        lo[0] = std::min(lo[0], i);
        lo[1] = std::min(lo[1], j);
        hi[0] = std::max(hi[0], i);
        hi[1] = std::max(hi[1], j);
      }
    std::vector<fm::UvLookup> lookups(textured.textured.size());
    std::vector<int> lookupOf(isTextured.size(), -1);
    for (std::size_t k = 0; k < textured.textured.size(); ++k)
      lookupOf[std::size_t(textured.textured[k].object)] = int(k);
    const double buildMs = MedianMs(opt.repeat, [&] {
      for (std::size_t k = 0; k < lookups.size(); ++k) lookups[k].Build(textured.textured[k].mesh);
    });
    std::size_t found = 0;
    const double lookupMs = MedianMs(opt.repeat, [&] {
      found = 0;
      for (std::size_t q = 0; q < queries.size(); ++q)
        found += lookups[std::size_t(lookupOf[std::size_t(queryObject[q])])]
                     .At(queries[q].first, queries[q].second)
                     .found;
    });

    std::vector<fm::UvLookup> pixelLookups(textured.textured.size());
    const double pixelBuildMs = MedianMs(opt.repeat, [&] {
      for (std::size_t k = 0; k < pixelLookups.size(); ++k)
        pixelLookups[k].BuildForPixels(textured.textured[k].mesh, sized.camera, lo[0], lo[1],
                                       hi[0] + 1, hi[1] + 1);
    });
    // Built afresh each time: the lookup makes the records its walks read when a pixel first
    // needs them, so the queries of a lookup asked before could cost less.
    std::size_t settled = 0;
    const double pixelMs =
        MedianMs(opt.repeat,
                 [&] {
                   for (std::size_t k = 0; k < pixelLookups.size(); ++k)
                     pixelLookups[k].BuildForPixels(textured.textured[k].mesh, sized.camera, lo[0],
                                                    lo[1], hi[0] + 1, hi[1] + 1);
                   settled = 0;
                   fm::UvHit hit;
                   for (std::size_t q = 0; q < queries.size(); ++q)
                     settled +=
                         pixelLookups[std::size_t(lookupOf[std::size_t(queryObject[q])])].AtPixel(
                             queryPixel[q].first, queryPixel[q].second, queries[q].first,
                             queries[q].second, hit);
                 });

    const char* name = std::strrchr(opt.clip.c_str(), '/');
    name = name ? name + 1 : opt.clip.c_str();
    std::printf(
        "clip %s, frame %d, %dx%d, threads %d, median of %d (advection to the frame: %.0f ms)\n",
        name, frame, sized.width, sized.height, opt.threads, opt.repeat, advanceMs);
    std::printf("  textured pixels   %zu of %zu hit (%zu samples)\n", texturedPixels, hitPixels,
                samples);
    std::printf("  RenderFrame, textures removed   %9.2f ms\n", bareMs);
    std::printf("  RenderFrame, textured           %9.2f ms\n", texturedMs);
    std::printf("  texturing adds                  %+8.1f%% (median over the pairs; %+.1f%% to %+.1f%%)\n",
                100.0 * addedShare,
                100.0 * *std::min_element(addedRuns.begin(), addedRuns.end()),
                100.0 * *std::max_element(addedRuns.begin(), addedRuns.end()));
    std::printf("  (removed, with depth+normal+id  %9.2f ms)\n", buffersMs);
    std::printf("  ApplyTextures alone             %9.2f ms\n", std::max(passMs - copyMs, 0.0));
    std::printf("  one thread: BuildForPixels      %9.2f ms\n", pixelBuildMs);
    // The queries' share of a build and its queries: the build's median taken out, at least 0
    // (the two medians come from different runs).
    const double queryMs = std::max(pixelMs - pixelBuildMs, 0.0);
    std::printf("  one thread: AtPixel             %9.2f ms = %.0f ns a pixel (%zu settled)\n",
                queryMs, 1e6 * queryMs / double(std::max<std::size_t>(queries.size(), 1)), settled);
    std::printf("  one thread: UvLookup::Build     %9.2f ms (whole meshes)\n", buildMs);
    std::printf("  one thread: UvLookup::At        %9.2f ms = %.0f ns a pixel (%zu found)\n",
                lookupMs, 1e6 * lookupMs / double(std::max<std::size_t>(queries.size(), 1)), found);
    std::printf("  hash of textured RGBA+UV        %016llx\n",
                (unsigned long long)Hash(result.rgba, scratch.uv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "texture_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
