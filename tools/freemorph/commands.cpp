#include "tools/freemorph/commands.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include "anim/clip.h"
#include "tools/freemorph/clip_frames.h"

namespace fm::cli {
namespace {

constexpr int kCoefficientsPerQuadric = 10;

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

// "24 fps", "30000/1001 fps (29.97)".
std::string Rate(FrameRate rate) {
  if (rate.den == 1) return std::to_string(rate.num) + " fps";
  return std::to_string(rate.num) + "/" + std::to_string(rate.den) + " fps (" +
         Num(rate.FramesPerSecond()) + ")";
}

std::string Bytes(std::uintmax_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

}  // namespace

void RunValidate(const std::string& clipPath, std::ostream& out) {
  const Clip clip = LoadClip(clipPath);
  clip.SceneAt(double(clip.Frames().first));
  out << clipPath << ": ok\n" << std::flush;
}

void RunInfo(const std::string& scenePath, std::ostream& out) {
  const Clip clip = LoadClip(scenePath);
  const FrameRange frames = clip.Frames();
  const SceneData scene = clip.SceneAt(double(frames.first));
  const CameraView<double>& cam = scene.camera;

  out << "scene: " << scenePath << "\n";
  out << "frames: " << frames.first << "-" << frames.last << " (" << frames.Count()
      << (frames.Count() == 1 ? " frame" : " frames") << ") at " << Rate(clip.Rate())
      << (clip.Animated() ? "" : ", no timeline") << "; what follows is frame " << frames.first
      << "\n";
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
