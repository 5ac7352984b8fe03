#include "tools/freemorph/commands.h"

#include <algorithm>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

#include "anim/blend_table.h"
#include "anim/clip.h"
#include "anim/texturing.h"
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

// A tree operator as the scene file names it.
std::string NodeName(NodeOp op) {
  if (const BlendInfo* blend = BlendInfoOf(op)) return std::string(blend->name);
  switch (op) {
    case NodeOp::Union: return "union";
    case NodeOp::Intersection: return "intersection";
    case NodeOp::Subtraction: return "subtraction";
    case NodeOp::Morph: return "morph";
    case NodeOp::Negate: return "negate";
    default: return "leaf";
  }
}

}  // namespace

void RunValidate(const std::string& clipPath, std::ostream& out) {
  const Clip clip = LoadClip(clipPath);
  clip.SceneAt(double(clip.Frames().first));
  ClipTextures textures(clip);  // seeds every textured object: a surface too small fails here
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
  auto bounds = [&](const Box<double>& b) {
    if (b.Empty())
      out << "empty";
    else
      out << Vec(b.lo) << " .. " << Vec(b.hi);
  };
  auto quadrics = [](const FreeFormData& ff) {
    return std::size_t(kCoefficientsPerQuadric) * (1 + ff.perturbations.size());
  };
  auto named = [](const std::string& name) { return name.empty() ? "(unnamed)" : name; };
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const FreeFormData& ff = scene.objects[i];
    const std::size_t n = quadrics(ff);
    coefficients += n;
    out << "  [" << i << "] " << named(ff.name) << ": degree " << ff.degree << ", "
        << ff.perturbations.size()
        << (ff.perturbations.size() == 1 ? " perturbation, " : " perturbations, ") << n
        << " coefficients, bounds ";
    bounds(ff.bounds);
    out << "\n";
  }
  if (!scene.morphs.empty()) out << "morphs: " << scene.morphs.size() << "\n";
  for (std::size_t i = 0; i < scene.morphs.size(); ++i) {
    const MorphData& m = scene.morphs[i];
    const std::size_t n = quadrics(m.from) + quadrics(m.to);
    coefficients += n;
    out << "  [" << i << "] " << named(m.name) << ": s " << Num(m.s) << ", "
        << m.from.perturbations.size() << " + " << m.to.perturbations.size()
        << " perturbations, " << n << " coefficients\n";
  }
  if (!scene.trees.empty()) out << "trees: " << scene.trees.size() << "\n";
  for (std::size_t i = 0; i < scene.trees.size(); ++i) {
    const TreeData& t = scene.trees[i];
    std::size_t n = 0, perturbations = 0;
    for (const FreeFormData& leaf : t.leaves) {
      n += quadrics(leaf);
      perturbations += leaf.perturbations.size();
    }
    coefficients += n;
    // Operators by name, in the order they first appear in the postfix list.
    std::vector<std::pair<std::string, int>> ops;
    for (const TreeNode<double>& node : t.nodes) {
      if (node.op.op == NodeOp::Leaf) continue;
      const std::string name = NodeName(node.op.op);
      auto it = std::find_if(ops.begin(), ops.end(), [&](const auto& o) { return o.first == name; });
      if (it == ops.end())
        ops.emplace_back(name, 1);
      else
        ++it->second;
    }
    out << "  [" << i << "] " << named(t.name) << ": " << t.leaves.size()
        << (t.leaves.size() == 1 ? " leaf, " : " leaves, ") << perturbations
        << (perturbations == 1 ? " perturbation, " : " perturbations, ");
    for (const auto& [name, count] : ops) out << count << " " << name << ", ";
    out << n << " coefficients, bounds ";
    bounds(t.bounds);
    out << "\n";
  }
  // Textured objects, seeded at the first frame.
  ClipTextures textures(clip);
  SceneData seeded;
  textures.Attach(clip.DescriptionAt(double(frames.first)), seeded);
  if (!seeded.textured.empty()) out << "textured: " << seeded.textured.size() << "\n";
  for (const TexturedObject& t : seeded.textured) {
    const TextureMesh& m = t.mesh;
    out << "  [" << t.object << "] " << named(scene.objects[std::size_t(t.object)].name) << ": "
        << (t.source.kind == TextureSource::Kind::Image ? t.source.path : std::string("checker"))
        << ", " << m.positions.size() << " samples, " << m.triangles.size() << " triangles, "
        << m.uPeriods.size() << (m.uPeriods.size() == 1 ? " chart" : " charts") << ", spacing "
        << Num(m.spacing) << "\n";
  }
  std::error_code ec;
  const std::uintmax_t fileSize = std::filesystem::file_size(scenePath, ec);
  out << "description: " << (ec ? std::string("unknown size") : Bytes(fileSize))
      << " of scene file, " << coefficients << " coefficients, "
      << Bytes(coefficients * sizeof(double)) << " as doubles\n"
      << std::flush;
}

}  // namespace fm::cli
