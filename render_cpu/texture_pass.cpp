#include "render_cpu/texture_pass.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/camera.h"
#include "core/error.h"
#include "core/mip_texture.h"
#include "core/pixel_rays.h"
#include "core/shading.h"
#include "core/texture_lookup.h"
#include "render_cpu/texture_image.h"

namespace fm {
namespace {

// Hits a thread takes at a time: neighbours in a tile, so that lookups share cells and texture
// tiles.
constexpr std::size_t kHitsPerChunk = 2048;

// Each image decoded and MIP-mapped once per process, and again when the file's modification
// time or size changes (a file that cannot be stat'ed is read every time, so that its error is
// the reader's).
class ImageCache {
 public:
  std::shared_ptr<const MipTexture> Get(const std::string& path) {
    std::error_code error;
    const auto time = std::filesystem::last_write_time(path, error);
    const std::uintmax_t size = error ? 0 : std::filesystem::file_size(path, error);
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!error) {
      const auto found = images_.find(path);
      if (found != images_.end() && found->second.time == time && found->second.size == size)
        return found->second.texture;
    }
    auto texture = std::make_shared<const MipTexture>(ReadTextureImage(path));
    if (!error) images_[path] = {time, size, texture};
    return texture;
  }

 private:
  struct Entry {
    std::filesystem::file_time_type time;
    std::uintmax_t size = 0;
    std::shared_ptr<const MipTexture> texture;
  };
  std::mutex mutex_;
  std::map<std::string, Entry> images_;
};

ImageCache& Images() {
  static ImageCache cache;
  return cache;
}

// Lookups kept from call to call, so that rebuilding one each frame reuses its storage instead of
// touching fresh memory. Which lookup a call gets has no effect on what it computes.
class LookupPool {
 public:
  std::unique_ptr<UvLookup> Take() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (free_.empty()) return std::make_unique<UvLookup>();
    std::unique_ptr<UvLookup> l = std::move(free_.back());
    free_.pop_back();
    return l;
  }
  void Give(std::unique_ptr<UvLookup> l) {
    const std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(l));
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<UvLookup>> free_;
};

LookupPool& Lookups() {
  static LookupPool pool;
  return pool;
}

struct Target {
  const TexturedObject* textured;
  // By the pixels' rays; for the hits those do not settle, by nearest triangle (built only when
  // there are such hits, for the box of their points).
  std::unique_ptr<UvLookup> pixels, nearest;
  MaterialView<double> material;
  std::shared_ptr<const MipTexture> image;  // an image texture's texels
  // Per chart: whether t is clamped. An angular chart whose samples' v stays within [0, 1] is a
  // sphere's polar angle, whose image rows end at the poles; repeats along v (v beyond 1, a
  // cylinder's height, planar charts) tile.
  std::vector<char> clampV;

  Target(const TexturedObject& t, const MaterialView<double>& m) : textured(&t), material(m) {}

  // Queries will be at the pixels of [x0, x1) × [y0, y1).
  void Build(const CameraView<double>& camera, int x0, int y0, int x1, int y1,
             const ParallelFor& parallel) {
    pixels = Lookups().Take();
    pixels->BuildForPixels(textured->mesh, camera, x0, y0, x1, y1, parallel);
    const TextureMesh& mesh = textured->mesh;
    clampV.assign(mesh.uPeriods.size(), 1);
    for (std::size_t c = 0; c < mesh.uPeriods.size(); ++c)
      if (!(mesh.uPeriods[c] > 0.0)) clampV[c] = 0;
    for (std::size_t v = 0; v < mesh.uvs.size() && v < mesh.charts.size(); ++v) {
      const int c = mesh.charts[v];
      const double vv = mesh.uvs[v].y;
      if (c >= 0 && c < int(clampV.size()) && !(vv >= 0.0 && vv <= 1.0)) clampV[std::size_t(c)] = 0;
    }
  }

  // Queries the pixels leave will be at `points`.
  void BuildNearest(const std::vector<Vec3<double>>& points, const ParallelFor& parallel) {
    nearest = Lookups().Take();
    nearest->Build(textured->mesh, points, parallel);
  }

  ~Target() {
    if (pixels) Lookups().Give(std::move(pixels));
    if (nearest) Lookups().Give(std::move(nearest));
  }
  Target(Target&&) = default;

  bool ClampV(int chart) const {
    return chart >= 0 && chart < int(clampV.size()) && clampV[std::size_t(chart)];
  }
};

// What the pass works from at a hit: its pixel, the pixel's ray (from `origin` along `direction`
// unnormalised as PixelRays::Unnormalised gives it, and along `unit` as CameraRay gives it from
// the same origin), and the surface point and unit normal the geometry left there.
struct HitPoint {
  int i, j;
  Vec3<double> origin, direction, unit;
  Vec3<double> p, n;
};

// False where the hit's depth or normal is unusable (not Colourable). `perWidth` is 1 / width.
bool HitAt(const PixelRays& rays, int width, double perWidth, const TexturedHit& hit,
           HitPoint& at) {
  if (!Colourable(hit)) return false;
  at.n = glm::normalize(Vec3<double>(hit.normal[0], hit.normal[1], hit.normal[2]));
  // The row by a product rather than an integer division: (pixel + ½) / width lies at least
  // ½ / width from a whole number, far beyond the product's rounding.
  at.j = int((double(hit.pixel) + 0.5) * perWidth);
  at.i = int(hit.pixel - std::uint32_t(at.j) * std::uint32_t(width));
  rays.Unnormalised(at.i, at.j, at.origin, at.direction);
  at.unit = rays.Normalised(at.origin, at.direction).direction;
  at.p = at.origin + double(hit.depth) * at.unit;
  return true;
}

// The threads of `threads` as RenderSettings::threads gives it (0: the machine's), at least one.
int ThreadCount(int threads) {
  return std::max(threads > 0 ? threads : int(std::thread::hardware_concurrency()), 1);
}

// Threads kept for the length of a frame's pass, so that each of its parallel steps (the
// lookups' builds have several) does not start and join threads of its own, at some 50–100 µs
// each on a small machine. Run lends them to one step at a time, with the caller's thread.
class ThreadTeam {
 public:
  // `count` threads in all, the caller's among them.
  explicit ThreadTeam(int count) {
    for (int t = 1; t < count; ++t) helpers_.emplace_back([this] { Serve(); });
  }
  ~ThreadTeam() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : helpers_) t.join();
  }
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  // Runs work(k) for every k in [0, pieces), each once, on the team, and returns when all have
  // run; rethrows the first exception any of them threw.
  void Run(int pieces, const std::function<void(int)>& work) {
    if (pieces <= 0) return;
    if (helpers_.empty() || pieces == 1) {
      for (int k = 0; k < pieces; ++k) work(k);
      return;
    }
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      work_ = &work;
      pieces_ = pieces;
      next_.store(0);
      failure_ = nullptr;
      ++step_;
    }
    wake_.notify_all();
    Take(work, pieces);
    // Every piece is taken: no helper joins from now on, and those that joined finish theirs.
    std::unique_lock<std::mutex> lock(mutex_);
    work_ = nullptr;
    done_.wait(lock, [&] { return joined_ == 0; });
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
  }

 private:
  // Pieces until none is left; an exception is kept for Run, and the other pieces still run.
  void Take(const std::function<void(int)>& work, int pieces) {
    for (int k; (k = next_.fetch_add(1)) < pieces;) {
      try {
        work(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!failure_) failure_ = std::current_exception();
      }
    }
  }

  // A helper joins each step it wakes for while the step is open; one that wakes after the
  // caller took the last piece has nothing to do.
  void Serve() {
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || step_ != seen; });
      if (stop_) return;
      seen = step_;
      if (!work_) continue;
      const std::function<void(int)>& work = *work_;
      const int pieces = pieces_;
      ++joined_;
      lock.unlock();
      Take(work, pieces);
      lock.lock();
      if (--joined_ == 0) done_.notify_one();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* work_ = nullptr;  // the open step's, while it is open
  int pieces_ = 0;
  std::atomic<int> next_{0};  // the open step's next piece
  int joined_ = 0;            // helpers working on the step
  std::uint64_t step_ = 0;    // steps so far
  bool stop_ = false;
  std::exception_ptr failure_;
  std::vector<std::thread> helpers_;
};

void CheckSize(std::size_t size, std::size_t expected, const char* name) {
  if (size != expected)
    throw ValueError(std::string("texture pass: the frame's ") + name + " buffer holds " +
                     std::to_string(size) + " values, not " + std::to_string(expected));
}

}  // namespace

// What a frame's pass keeps from its start to its end: the textured objects' lookups, images
// and materials, and the pixels' rays.
struct TexturePass::State {
  const SceneData& scene;
  FrameBuffers& frame;
  bool uv;
  std::vector<Target> targets;
  PixelRays rays;
  double perWidth;  // 1 / the frame's width
  // The pass's threads, for its builds and its hits, started when a step first needs them
  // (mutable: lending them changes nothing the pass computes).
  int threads;
  mutable std::unique_ptr<ThreadTeam> team;
  // Whether the lookups are built (or their build failed: then nothing is coloured).
  std::atomic<bool> ready{false}, failed{false};

  State(const SceneData& s, FrameBuffers& f, bool u, int t)
      : scene(s),
        frame(f),
        uv(u),
        perWidth(f.width > 0 ? 1.0 / double(f.width) : 0.0),
        threads(ThreadCount(t)) {}

  ThreadTeam& Team() const {
    if (!team) team = std::make_unique<ThreadTeam>(threads);
    return *team;
  }

  // The target of a hit's object by the pass's table (TexturePass::targetOf_), or null.
  const Target* TargetOf(const std::vector<int>& targetOf, const TexturedHit& h) const {
    const int k =
        h.object >= 0 && h.object < int(targetOf.size()) ? targetOf[std::size_t(h.object)] : -1;
    return k < 0 ? nullptr : &targets[std::size_t(k)];
  }

  // The colour of a hit's texture where the lookup put it.
  Vec3<double> TextureColour(const Target& target, const HitPoint& at, const UvHit& hit) const {
    const TextureSource& source = target.textured->source;
    if (!hit.found) return target.material.color;  // the samples give no coordinates
    if (source.kind == TextureSource::Kind::Checker) return CheckerColor(source, hit.uv);
    Vec3<double> dPdx, dPdy;
    rays.Footprint(at.origin, at.direction, at.p, at.n, dPdx, dPdy);
    return target.image->Sample(
        hit.uv.x, hit.uv.y, glm::dot(hit.dUdP, dPdx), glm::dot(hit.dVdP, dPdx),
        glm::dot(hit.dUdP, dPdy), glm::dot(hit.dVdP, dPdy), TextureWrap::Periodic,
        target.ClampV(hit.chart) ? TextureWrap::Clamp : TextureWrap::Periodic);
  }

  // The hit's pixel shaded with the texture's colour there.
  void Shade(const TexturedHit& h, const Target& target, const HitPoint& at,
             const UvHit& hit) const {
    MaterialView<double> material = target.material;
    material.color = TextureColour(target, at, hit);
    const Vec3<double> c = ShadeBlinnPhong(material, scene.lights.data(), int(scene.lights.size()),
                                           at.p, at.n, -at.unit);
    float* rgba = &frame.rgba[std::size_t(h.pixel) * 4];
    rgba[0] = float(c.x);
    rgba[1] = float(c.y);
    rgba[2] = float(c.z);
    rgba[3] = 1.0f;
    if (uv && hit.found) {
      frame.uv[std::size_t(h.pixel) * 2 + 0] = float(hit.uv.x);
      frame.uv[std::size_t(h.pixel) * 2 + 1] = float(hit.uv.y);
    }
  }

  // The pass's threads, lent to a lookup's build.
  ParallelFor Parallel() const {
    return [this](int pieces, const std::function<void(int)>& work) { Team().Run(pieces, work); };
  }
};

TexturePass::TexturePass(const SceneData& scene, FrameBuffers& frame, int threads, bool uv,
                         bool buildNow) {
  if (scene.textured.empty()) return;
  if (threads < 0) throw ValueError("thread count must not be negative");
  if (frame.width != scene.width || frame.height != scene.height ||
      scene.camera.width != frame.width || scene.camera.height != frame.height)
    throw ValueError("texture pass: the frame is " + std::to_string(frame.width) + "x" +
                     std::to_string(frame.height) + ", the scene's camera " +
                     std::to_string(scene.camera.width) + "x" +
                     std::to_string(scene.camera.height));
  const std::size_t pixels =
      std::size_t(std::max(frame.width, 0)) * std::size_t(std::max(frame.height, 0));
  CheckSize(frame.rgba.size(), 4 * pixels, "rgba");

  // Everything that can fail is checked before a pixel changes.
  auto state = std::make_unique<State>(scene, frame, uv, threads);
  std::vector<int> targetOf(scene.objects.size(), -1);
  for (std::size_t k = 0; k < scene.textured.size(); ++k) {
    const TexturedObject& t = scene.textured[k];
    if (t.object < 0 || t.object >= int(scene.objects.size()))
      throw ValueError("texture pass: textured object " + std::to_string(t.object) +
                       " is not an object of the scene");
    if (targetOf[std::size_t(t.object)] >= 0)
      throw ValueError("texture pass: object " + std::to_string(t.object) + " is textured twice");
    const int material = scene.objects[std::size_t(t.object)].material;
    if (material < 0 || material >= int(scene.materials.size()))
      throw ValueError("texture pass: object " + std::to_string(t.object) + " has no material " +
                       std::to_string(material));
    targetOf[std::size_t(t.object)] = int(k);
  }
  std::vector<std::shared_ptr<const MipTexture>> images(scene.textured.size());
  for (std::size_t k = 0; k < scene.textured.size(); ++k)
    if (scene.textured[k].source.kind == TextureSource::Kind::Image)
      images[k] = Images().Get(scene.textured[k].source.path);

  std::vector<Target>& targets = state->targets;
  targets.reserve(scene.textured.size());
  for (std::size_t k = 0; k < scene.textured.size(); ++k) {
    const TexturedObject& t = scene.textured[k];
    const int material = scene.objects[std::size_t(t.object)].material;
    targets.emplace_back(t, scene.materials[std::size_t(material)]);
    targets.back().image = images[k];
  }
  if (uv) frame.uv.assign(2 * pixels, 0.0f);

  state->rays = PixelRays(scene.camera, 0, 0, frame.width, frame.height);
  state_ = std::move(state);
  targetOf_ = std::move(targetOf);
  // A lookup for each textured object over the frame's pixels (it keeps those its triangles
  // cover), one object after another, each built on all the threads.
  if (buildNow) Build(/*onThreads=*/true);
}

void TexturePass::Build(bool onThreads) {
  State& s = *state_;
  const ParallelFor parallel = onThreads ? s.Parallel() : ParallelFor();
  try {
    for (Target& target : s.targets)
      target.Build(s.scene.camera, 0, 0, s.frame.width, s.frame.height, parallel);
  } catch (...) {
    s.failed.store(true);
    s.ready.store(true);
    s.ready.notify_all();
    throw;
  }
  s.ready.store(true);
  s.ready.notify_all();
}

void TexturePass::BuildLookups() {
  if (state_ && !state_->ready.load()) Build(/*onThreads=*/false);
}

bool TexturePass::Ready() const { return !state_ || state_->ready.load(); }

bool TexturePass::WaitReady() const {
  if (!state_) return true;
  state_->ready.wait(false);
  return !state_->failed.load();
}

TexturePass::~TexturePass() = default;

bool TexturePass::Colour(const TexturedHit& h) const {
  if (!state_) return true;  // nothing is textured
  const State& s = *state_;
  const Target* target = s.TargetOf(targetOf_, h);
  HitPoint at;
  if (!target || !HitAt(s.rays, s.frame.width, s.perWidth, h, at)) return true;
  UvHit hit;
  if (!target->pixels->AtPixel(at.i, at.j, at.origin, at.direction, at.p, at.n, hit)) return false;
  s.Shade(h, *target, at, hit);
  return true;
}

void TexturePass::ColourAll(const std::vector<TexturedHit>& hits) {
  if (!state_) return;
  // Hits a thread takes at a time; the few the pixels' lookups leave, gathered for Finish.
  const int chunks = int((hits.size() + kHitsPerChunk - 1) / kHitsPerChunk);
  std::mutex mutex;
  std::vector<TexturedHit> left;
  BuildLookups();  // when the constructor left them
  state_->Team().Run(chunks, [&](int chunk) {
    const std::size_t end = std::min(hits.size(), std::size_t(chunk + 1) * kHitsPerChunk);
    for (std::size_t h = std::size_t(chunk) * kHitsPerChunk; h < end; ++h)
      if (!Colour(hits[h])) {
        const std::lock_guard<std::mutex> lock(mutex);
        left.push_back(hits[h]);
      }
  });
  Finish(left);
}

void TexturePass::Finish(const std::vector<TexturedHit>& left) {
  if (!state_ || left.empty() || !WaitReady()) return;
  State& s = *state_;
  // Their points per target: a lookup built for just those (the same whatever order they came
  // in), which costs far less than one for the mesh when they are few, as they nearly always are
  // (grazing hits at the silhouette).
  std::vector<std::vector<Vec3<double>>> points(s.targets.size());
  for (const TexturedHit& h : left) {
    const Target* target = s.TargetOf(targetOf_, h);
    HitPoint at;
    if (!target || !HitAt(s.rays, s.frame.width, s.perWidth, h, at)) continue;
    points[std::size_t(target - s.targets.data())].push_back(at.p);
  }
  const ParallelFor parallel = s.Parallel();
  for (std::size_t k = 0; k < s.targets.size(); ++k)
    if (!points[k].empty()) s.targets[k].BuildNearest(points[k], parallel);
  constexpr std::size_t kLeftPerPiece = 64;
  s.Team().Run(int((left.size() + kLeftPerPiece - 1) / kLeftPerPiece), [&](int piece) {
    for (std::size_t q = std::size_t(piece) * kLeftPerPiece,
                     e = std::min(left.size(), q + kLeftPerPiece);
         q < e; ++q) {
      const TexturedHit& h = left[q];
      const Target* target = s.TargetOf(targetOf_, h);
      HitPoint at;
      if (!target || !HitAt(s.rays, s.frame.width, s.perWidth, h, at)) continue;
      s.Shade(h, *target, at, target->nearest ? target->nearest->At(at.p, at.n) : UvHit{});
    }
  });
}

void TextureHits(const SceneData& scene, const std::vector<TexturedHit>& hits, FrameBuffers& frame,
                 int threads, bool uv) {
  if (scene.textured.empty()) return;
  const std::size_t pixels =
      std::size_t(std::max(frame.width, 0)) * std::size_t(std::max(frame.height, 0));
  for (const TexturedHit& h : hits)
    if (h.pixel >= pixels)
      throw ValueError("texture pass: a hit at pixel " + std::to_string(h.pixel) +
                       " is beyond the frame's " + std::to_string(pixels));
  TexturePass pass(scene, frame, threads, uv);
  pass.ColourAll(hits);
}

std::vector<char> TexturedObjects(const SceneData& scene) {
  if (scene.textured.empty()) return {};
  std::vector<char> textured(scene.objects.size(), 0);
  for (const TexturedObject& t : scene.textured)
    if (t.object >= 0 && t.object < int(textured.size())) textured[std::size_t(t.object)] = 1;
  return textured;
}

std::vector<TexturedHit> TexturedHitsOf(const SceneData& scene, const FrameBuffers& geometry) {
  if (scene.textured.empty()) return {};
  const std::size_t pixels =
      std::size_t(std::max(geometry.width, 0)) * std::size_t(std::max(geometry.height, 0));
  CheckSize(geometry.depth.size(), pixels, "depth");
  CheckSize(geometry.normal.size(), 3 * pixels, "normal");
  CheckSize(geometry.object.size(), pixels, "object");
  const std::vector<char> textured = TexturedObjects(scene);
  std::vector<TexturedHit> hits;
  for (std::size_t idx = 0; idx < pixels; ++idx) {
    const int object = geometry.object[idx];
    if (object < 0 || object >= int(textured.size()) || !textured[std::size_t(object)]) continue;
    const float* n = &geometry.normal[idx * 3];
    hits.push_back({std::uint32_t(idx), object, geometry.depth[idx], {n[0], n[1], n[2]}});
  }
  return hits;
}

void ApplyTextures(const SceneData& scene, FrameBuffers& frame, int threads, bool uv) {
  if (scene.textured.empty()) return;
  TextureHits(scene, TexturedHitsOf(scene, frame), frame, threads, uv);
}

}  // namespace fm
