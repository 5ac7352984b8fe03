#include "render_cpu/texture_pass.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/camera.h"
#include "core/color.h"
#include "core/error.h"
#include "core/shading.h"
#include "core/texture_lookup.h"

namespace fm {
namespace {

// Hits a thread takes at a time: neighbours in a tile, so that lookups share cells and texture
// tiles.
constexpr std::size_t kHitsPerChunk = 2048;

// How a file's stored values map to linear RGB, decided once per texture from its header: the
// transfer function tabulated (TransferTable), or none for linear data.
struct Decoding {
  std::shared_ptr<const TransferTable> table;  // null: linear
  double gamma = 0.0;  // a power law's exponent, which goes on beyond 1 (sRGB: 0, clamped at 1)

  double operator()(double x) const {
    if (!table) return x;
    return x > 1.0 && gamma > 0.0 ? std::pow(x, gamma) : (*table)(x);
  }
};

Decoding Srgb() {
  static const auto table =
      std::make_shared<const TransferTable>([](double x) { return SrgbToLinear(x); });
  return {table};
}

Decoding Gamma(double g) {
  return {std::make_shared<const TransferTable>([g](double x) { return std::pow(x, g); }), g};
}

// The file's colour space as OpenImageIO reports it ("sRGB", "Gamma2.2", "linear", ...); when it
// names none we know, integer data is taken as sRGB (what 8-bit images hold) and float data as
// linear.
Decoding DecodingOf(const OIIO::ImageSpec& spec) {
  const std::string space = spec.get_string_attribute("oiio:ColorSpace");
  using OIIO::Strutil::istarts_with;
  if (OIIO::Strutil::iequals(space, "sRGB")) return Srgb();
  for (const char* prefix : {"GammaCorrected", "Gamma"}) {
    if (istarts_with(space, prefix)) {
      const double g = OIIO::Strutil::stof(space.substr(std::string(prefix).size()));
      if (g > 0.0 && IsFinite(g)) return Gamma(g);
    }
  }
  if (istarts_with(space, "lin") || OIIO::Strutil::icontains(space, "linear")) return {};
  return spec.format.is_floating_point() ? Decoding{} : Srgb();
}

// One texture cache for the process, so that an image is read once for all the frames that use
// it. Created on first use with fixed attributes; left for the process's exit to release.
OIIO::TextureSystem& Textures() {
  static OIIO::TextureSystem* const system = [] {
    OIIO::TextureSystem* ts = OIIO::TextureSystem::create(/*shared=*/false);
    ts->attribute("automip", 1);            // MIP levels for plain images: minified lookups filter
    ts->attribute("unassociatedalpha", 1);  // colour as stored, not multiplied by alpha
    ts->attribute("gray_to_rgb", 1);        // a grey image gives grey, not red
    ts->attribute("max_memory_MB", 512.0f);
    return ts;
  }();
  return *system;
}

// The calling thread's lookup state in the shared texture system.
class ThreadInfo {
 public:
  ThreadInfo() : info_(Textures().create_thread_info()) {}
  ~ThreadInfo() { Textures().destroy_thread_info(info_); }
  ThreadInfo(const ThreadInfo&) = delete;
  ThreadInfo& operator=(const ThreadInfo&) = delete;
  OIIO::TextureSystem::Perthread* Get() const { return info_; }

 private:
  OIIO::TextureSystem::Perthread* info_;
};

std::string TrimmedError(std::string message, const char* fallback) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  return message.empty() ? fallback : message;
}

struct ImageTexture {
  OIIO::TextureSystem::TextureHandle* handle = nullptr;
  Decoding decoding;
};

// Opens the image (re-reading it when it changed on disk since it was cached) or throws IoError.
ImageTexture OpenImage(const std::string& path) {
  OIIO::TextureSystem& ts = Textures();
  const OIIO::ustring name(path);
  const OIIO::ImageSpec* spec = nullptr;
  OIIO::TextureSystem::TextureHandle* handle = nullptr;
  for (int attempt = 0; attempt < 2 && !spec; ++attempt) {
    // First only if changed; then unconditionally, in case a failure was cached.
    ts.invalidate(name, /*force=*/attempt > 0);
    handle = ts.get_texture_handle(name);
    spec = handle && ts.good(handle) ? ts.imagespec(handle) : nullptr;
  }
  if (!spec) throw IoError(path, TrimmedError(ts.geterror(), "cannot be read as a texture"));
  ts.geterror();  // a failed first attempt leaves its message behind
  return {handle, DecodingOf(*spec)};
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
  std::unique_ptr<UvLookup> lookup;
  MaterialView<double> material;
  ImageTexture image;
  // Per chart: whether t is clamped. An angular chart whose samples' v stays within [0, 1] is a
  // sphere's polar angle, whose image rows end at the poles; repeats along v (v beyond 1, a
  // cylinder's height, planar charts) tile.
  std::vector<char> clampV;

  Target(const TexturedObject& t, const MaterialView<double>& m) : textured(&t), material(m) {}

  // Queries will be at points in [queryLo, queryHi] only.
  void Build(Vec3<double> queryLo, Vec3<double> queryHi) {
    lookup = Lookups().Take();
    lookup->Build(textured->mesh, queryLo, queryHi);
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

  ~Target() {
    if (lookup) Lookups().Give(std::move(lookup));
  }
  Target(Target&&) = default;

  bool ClampV(int chart) const {
    return chart >= 0 && chart < int(clampV.size()) && clampV[std::size_t(chart)];
  }
};

// Where the ray meets the plane through p with normal n, less p; 0 when it runs along the plane
// or meets it behind its origin.
Vec3<double> OnTangentPlane(const Ray<double>& ray, Vec3<double> p, Vec3<double> n) {
  const double along = glm::dot(ray.direction, n);
  if (!(std::fabs(along) > 1e-12)) return Vec3<double>(0.0);
  const double t = glm::dot(p - ray.origin, n) / along;
  if (!(t > 0.0) || !IsFinite(t)) return Vec3<double>(0.0);
  return ray.origin + t * ray.direction - p;
}

// The surface point and unit normal the geometry left at a hit, and the pixel's ray; false where
// depth or normal is unusable. What the lookup is asked and what its query box is made of.
bool HitAt(const CameraView<double>& camera, int width, const TexturedHit& hit, int& i, int& j,
           Ray<double>& ray, Vec3<double>& p, Vec3<double>& n) {
  const double depth = hit.depth;
  if (!IsFinite(depth)) return false;
  n = Vec3<double>(hit.normal[0], hit.normal[1], hit.normal[2]);
  const double length = glm::length(n);
  if (!(length > 0.0) || !IsFinite(length)) return false;
  n /= length;
  i = int(hit.pixel % std::uint32_t(width));
  j = int(hit.pixel / std::uint32_t(width));
  ray = CameraRay(camera, i, j);
  p = ray.origin + depth * ray.direction;
  return true;
}

// Runs `work` on `count` threads (the caller's among them) and rethrows the first exception any
// of them threw.
template <class Work>
void OnThreads(int count, const Work& work) {
  std::mutex mutex;
  std::exception_ptr failure;
  auto guarded = [&] {
    try {
      work();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < count; ++t) pool.emplace_back(guarded);
  guarded();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

void CheckSize(std::size_t size, std::size_t expected, const char* name) {
  if (size != expected)
    throw ValueError(std::string("texture pass: the frame's ") + name + " buffer holds " +
                     std::to_string(size) + " values, not " + std::to_string(expected));
}

}  // namespace

void TextureHits(const SceneData& scene, const std::vector<TexturedHit>& hits,
                 FrameBuffers& frame, int threads, bool uv) {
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
  for (const TexturedHit& h : hits)
    if (h.pixel >= pixels)
      throw ValueError("texture pass: a hit at pixel " + std::to_string(h.pixel) +
                       " is beyond the frame's " + std::to_string(pixels));

  // Everything that can fail is checked before a pixel changes.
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
  std::vector<ImageTexture> images(scene.textured.size());
  for (std::size_t k = 0; k < scene.textured.size(); ++k)
    if (scene.textured[k].source.kind == TextureSource::Kind::Image)
      images[k] = OpenImage(scene.textured[k].source.path);

  std::vector<Target> targets;
  targets.reserve(scene.textured.size());
  for (std::size_t k = 0; k < scene.textured.size(); ++k) {
    const TexturedObject& t = scene.textured[k];
    const int material = scene.objects[std::size_t(t.object)].material;
    targets.emplace_back(t, scene.materials[std::size_t(material)]);
    targets.back().image = images[k];
  }
  if (uv) frame.uv.assign(2 * pixels, 0.0f);
  auto targetOfHit = [&](const TexturedHit& h) -> int {
    return h.object >= 0 && h.object < int(targetOf.size()) ? targetOf[std::size_t(h.object)]
                                                            : -1;
  };

  const int chunks = int((hits.size() + kHitsPerChunk - 1) / kHitsPerChunk);
  int count = threads > 0 ? threads : int(std::thread::hardware_concurrency());
  count = std::clamp(count, 1, std::max(1, chunks));
  auto forEachChunk = [&](std::atomic<int>& next, const auto& visit) {
    for (int chunk; (chunk = next.fetch_add(1)) < chunks;) {
      const std::size_t end = std::min(hits.size(), std::size_t(chunk + 1) * kHitsPerChunk);
      for (std::size_t h = std::size_t(chunk) * kHitsPerChunk; h < end; ++h) visit(hits[h]);
    }
  };

  // The box of the points each target's lookup will be asked about (min and max, so the same
  // whatever thread saw which hit), then a lookup for each textured object in view, indexing
  // only what those queries reach; the objects shared out among the threads.
  const CameraView<double>& camera = scene.camera;
  std::vector<Vec3<double>> queryLo(targets.size(), Vec3<double>(Infinity<double>()));
  std::vector<Vec3<double>> queryHi(targets.size(), Vec3<double>(-Infinity<double>()));
  std::vector<char> inView(targets.size(), 0);
  {
    std::mutex mutex;
    std::atomic<int> nextChunk{0};
    OnThreads(count, [&] {
      std::vector<Vec3<double>> lo(targets.size(), Vec3<double>(Infinity<double>()));
      std::vector<Vec3<double>> hi(targets.size(), Vec3<double>(-Infinity<double>()));
      std::vector<char> seen(targets.size(), 0);
      forEachChunk(nextChunk, [&](const TexturedHit& h) {
        const int k = targetOfHit(h);
        if (k < 0) return;
        seen[std::size_t(k)] = 1;
        int i, j;
        Ray<double> ray;
        Vec3<double> p, n;
        if (!HitAt(camera, frame.width, h, i, j, ray, p, n)) return;
        lo[std::size_t(k)] = glm::min(lo[std::size_t(k)], p);  // a NaN coordinate leaves it
        hi[std::size_t(k)] = glm::max(hi[std::size_t(k)], p);
      });
      const std::lock_guard<std::mutex> lock(mutex);
      for (std::size_t k = 0; k < targets.size(); ++k) {
        queryLo[k] = glm::min(queryLo[k], lo[k]);
        queryHi[k] = glm::max(queryHi[k], hi[k]);
        inView[k] = inView[k] || seen[k];
      }
    });
  }
  std::atomic<int> nextTarget{0};
  OnThreads(std::min(count, int(targets.size())), [&] {
    for (int k; (k = nextTarget.fetch_add(1)) < int(targets.size());)
      if (inView[std::size_t(k)])
        targets[std::size_t(k)].Build(queryLo[std::size_t(k)], queryHi[std::size_t(k)]);
  });

  std::atomic<int> next{0};
  OnThreads(count, [&] {
    const ThreadInfo info;
    OIIO::TextureSystem& ts = Textures();
    OIIO::TextureOpt opt;
    opt.swrap = OIIO::TextureOpt::WrapPeriodic;
    // Trilinear MIP filtering, bilinear within a level: about half the cost of the default
    // anisotropic bicubic lookup.
    opt.mipmode = OIIO::TextureOpt::MipModeTrilinear;
    opt.interpmode = OIIO::TextureOpt::InterpBilinear;
    forEachChunk(next, [&](const TexturedHit& h) {
      const int k = targetOfHit(h);
      if (k < 0) return;
      const Target& target = targets[std::size_t(k)];
      int i, j;
      Ray<double> ray;
      Vec3<double> p, n;
      if (!HitAt(camera, frame.width, h, i, j, ray, p, n)) return;
      const UvHit hit = target.lookup->At(p, n);
      if (!hit.found) return;

      const TextureSource& source = target.textured->source;
      Vec3<double> color;
      if (source.kind == TextureSource::Kind::Checker) {
        color = CheckerColor(source, hit.uv);
      } else {
        // The footprint: where the neighbouring pixels' rays meet the tangent plane.
        const Vec3<double> dPdx = OnTangentPlane(CameraRay(camera, i + 1, j), p, n);
        const Vec3<double> dPdy = OnTangentPlane(CameraRay(camera, i, j + 1), p, n);
        opt.twrap = target.ClampV(hit.chart) ? OIIO::TextureOpt::WrapClamp
                                             : OIIO::TextureOpt::WrapPeriodic;
        float rgb[3] = {0.0f, 0.0f, 0.0f};
        if (!ts.texture(target.image.handle, info.Get(), opt, float(hit.uv.x), float(hit.uv.y),
                        float(glm::dot(hit.dUdP, dPdx)), float(glm::dot(hit.dVdP, dPdx)),
                        float(glm::dot(hit.dUdP, dPdy)), float(glm::dot(hit.dVdP, dPdy)), 3, rgb))
          throw IoError(source.path, TrimmedError(ts.geterror(), "texture lookup failed"));
        const Decoding& decode = target.image.decoding;
        color = {decode(rgb[0]), decode(rgb[1]), decode(rgb[2])};
      }
      MaterialView<double> material = target.material;
      material.color = color;
      const Vec3<double> c = ShadeBlinnPhong(material, scene.lights.data(),
                                             int(scene.lights.size()), p, n, -ray.direction);
      float* rgba = &frame.rgba[std::size_t(h.pixel) * 4];
      rgba[0] = float(c.x);
      rgba[1] = float(c.y);
      rgba[2] = float(c.z);
      rgba[3] = 1.0f;
      if (uv) {
        frame.uv[std::size_t(h.pixel) * 2 + 0] = float(hit.uv.x);
        frame.uv[std::size_t(h.pixel) * 2 + 1] = float(hit.uv.y);
      }
    });
  });
}

std::vector<char> TexturedObjects(const SceneData& scene) {
  if (scene.textured.empty()) return {};
  std::vector<char> textured(scene.objects.size(), 0);
  for (const TexturedObject& t : scene.textured)
    if (t.object >= 0 && t.object < int(textured.size())) textured[std::size_t(t.object)] = 1;
  return textured;
}

void ApplyTextures(const SceneData& scene, FrameBuffers& frame, int threads, bool uv) {
  if (scene.textured.empty()) return;
  const std::size_t pixels =
      std::size_t(std::max(frame.width, 0)) * std::size_t(std::max(frame.height, 0));
  CheckSize(frame.depth.size(), pixels, "depth");
  CheckSize(frame.normal.size(), 3 * pixels, "normal");
  CheckSize(frame.object.size(), pixels, "object");
  const std::vector<char> textured = TexturedObjects(scene);
  std::vector<TexturedHit> hits;
  for (std::size_t idx = 0; idx < pixels; ++idx) {
    const int object = frame.object[idx];
    if (object < 0 || object >= int(textured.size()) || !textured[std::size_t(object)]) continue;
    const float* n = &frame.normal[idx * 3];
    hits.push_back({std::uint32_t(idx), object, frame.depth[idx], {n[0], n[1], n[2]}});
  }
  TextureHits(scene, hits, frame, threads, uv);
}

}  // namespace fm
