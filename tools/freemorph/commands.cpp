#include "tools/freemorph/commands.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include "anim/scene_build.h"
#include "anim/scene_loader.h"
#include "core/error.h"
#include "tools/io/atomic_file.h"
#include "tools/io/frame_hash.h"
#include "tools/io/image_writer.h"

namespace fm::cli {
namespace {

constexpr int kCoefficientsPerQuadric = 10;

// The loader reports an unreadable file as a scene problem; the command line calls it an I/O error
// (exit 4), so look first.
void CheckReadable(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec) throw IoError(path, ec.message());
  if (std::filesystem::is_directory(status)) throw IoError(path, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, std::strerror(errno));
}

SceneData LoadScene(const std::string& scenePath) {
  CheckReadable(scenePath);
  return BuildScene(LoadSceneFile(scenePath));
}

// Six significant digits: for reading, not for reading back.
std::string Num(double x) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 6);
  return std::string(buf, result.ptr);
}

std::string Vec(const Vec3<double>& v) {
  std::string text = "(";  // appended piecewise: "literal" + string trips GCC 12's -Wrestrict
  text += Num(v.x);
  text += ", ";
  text += Num(v.y);
  text += ", ";
  text += Num(v.z);
  text += ")";
  return text;
}

// "tiles DONE/TOTAL" redrawn in place on a terminal, erased however the render ends.
class ProgressLine {
 public:
  explicit ProgressLine(std::ostream& err) : err_(err) {}
  ~ProgressLine() { err_ << "\r\x1b[2K" << std::flush; }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void Show(int tilesDone, int tiles) {
    err_ << "\rtiles " << tilesDone << "/" << tiles << std::flush;
  }

 private:
  std::ostream& err_;
};

std::string Bytes(std::uintmax_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

}  // namespace

void RunRender(const std::string& scenePath, const RenderOptions& options,
               const std::atomic<bool>& cancel, bool progressToErr, std::ostream& out,
               std::ostream& err) {
  const SceneData scene = LoadScene(scenePath);

  // Claimed before rendering, so an unwritable destination fails in a moment, not after a render.
  std::optional<AtomicFile> beauty, aov;
  if (!options.beautyPath.empty()) beauty.emplace(options.beautyPath);
  if (!options.aovPath.empty()) aov.emplace(options.aovPath);

  RenderControl control;
  control.cancel = &cancel;
  std::optional<ProgressLine> progress;
  if (progressToErr) {
    progress.emplace(err);
    control.progress = [&progress](int tilesDone, int tiles) { progress->Show(tilesDone, tiles); };
  }
  const FrameBuffers frame = RenderFrame(scene, options.settings, control);
  progress.reset();

  if (beauty) WriteBeautyImage(*beauty, frame);
  if (aov) WriteAovExr(*aov, frame);
  if (cancel.load()) throw Cancelled();
  for (std::optional<AtomicFile>* file : {&beauty, &aov}) {
    if (!*file) continue;
    (*file)->Commit();
    if (!options.quiet) out << "wrote " << (*file)->Target().string() << "\n";
  }
  if (options.md5) out << "md5 " << FrameMd5(frame) << "\n";
  out << std::flush;
}

void RunValidate(const std::string& scenePath, std::ostream& out) {
  LoadScene(scenePath);
  out << scenePath << ": ok\n" << std::flush;
}

void RunInfo(const std::string& scenePath, std::ostream& out) {
  const SceneData scene = LoadScene(scenePath);
  const CameraView<double>& cam = scene.camera;

  out << "scene: " << scenePath << "\n";
  out << "image: " << scene.width << "x" << scene.height << "\n";
  out << "camera: ";
  if (cam.orthographic)
    out << "orthographic, height " << Num(2.0 * cam.halfHeight);
  else
    out << "perspective, fov_y " << Num(2.0 * glm::degrees(std::atan(cam.tanHalfFovY))) << " deg";
  out << ", position " << Vec(cam.position) << ", forward " << Vec(cam.forward) << ", up "
      << Vec(cam.up) << "\n";
  out << "background: " << Vec(scene.background) << ", alpha " << Num(scene.backgroundAlpha)
      << "\n";
  out << "lights: " << scene.lights.size() << "\n";
  out << "materials: " << scene.materials.size() << "\n";
  out << "objects: " << scene.objects.size() << "\n";

  std::uintmax_t coefficients = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const FreeFormData& ff = scene.objects[i];
    const std::size_t n = std::size_t(kCoefficientsPerQuadric) * (1 + ff.perturbations.size());
    coefficients += n;
    out << "  [" << i << "] " << (ff.name.empty() ? "(unnamed)" : ff.name) << ": degree "
        << ff.degree << ", " << ff.perturbations.size()
        << (ff.perturbations.size() == 1 ? " perturbation, " : " perturbations, ") << n
        << " coefficients, bounds ";
    if (ff.bounds.Empty())
      out << "empty";
    else
      out << Vec(ff.bounds.lo) << " .. " << Vec(ff.bounds.hi);
    out << "\n";
  }
  std::error_code ec;
  const std::uintmax_t fileSize = std::filesystem::file_size(scenePath, ec);
  out << "description: " << (ec ? std::string("unknown size") : Bytes(fileSize))
      << " of scene file, " << coefficients << " coefficients, "
      << Bytes(coefficients * sizeof(double)) << " as doubles\n"
      << std::flush;
}

}  // namespace fm::cli
