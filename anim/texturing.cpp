#include "anim/texturing.h"

#include <cmath>
#include <filesystem>
#include <string>

#include "anim/clip.h"
#include "anim/scene_build.h"
#include "core/error.h"

namespace fm {
namespace {

Affine Translation(Vec3<double> t) { return {Mat3<double>(1.0), t}; }

Affine Scaling(Vec3<double> s) {
  Mat3<double> m(1.0);
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return {m, Vec3<double>(0.0)};
}

// The shortest rotation taking +z to the direction of `axis` (nonzero); a half turn about x for
// −z. It turns continuously with the axis, so an animated axis moves its samples smoothly.
Affine RotationFromZ(Vec3<double> axis) {
  const Vec3<double> a = glm::normalize(axis);
  const Vec3<double> z(0.0, 0.0, 1.0);
  const double c = glm::dot(z, a);
  if (c < -1.0 + 1e-12) {
    Mat3<double> m(1.0);
    m[1][1] = -1.0;
    m[2][2] = -1.0;
    return {m, Vec3<double>(0.0)};
  }
  // Rodrigues with k = z × a, |k| = sin: R = I + [k]× + [k]×² / (1 + c).
  const Vec3<double> k = glm::cross(z, a);
  Mat3<double> kx(0.0);  // column-major: kx[col][row]
  kx[1][0] = -k.z;
  kx[2][0] = k.y;
  kx[0][1] = k.z;
  kx[2][1] = -k.x;
  kx[0][2] = -k.y;
  kx[1][2] = k.x;
  return {Mat3<double>(1.0) + kx + (kx * kx) / (1.0 + c), Vec3<double>(0.0)};
}

Affine Canonical(const ShapeDesc& s) {
  switch (s.kind) {
    case ShapeKind::Quadric:
      return {};
    case ShapeKind::Sphere:
      return Compose(Translation(s.center), Scaling(Vec3<double>(s.radius)));
    case ShapeKind::Ellipsoid:
      return Compose(Translation(s.center), Scaling(s.radii));
    case ShapeKind::Plane:
      return Compose(Translation(s.offset * glm::normalize(s.normal)), RotationFromZ(s.normal));
    case ShapeKind::Cylinder:
      return Compose(Compose(Translation(s.center), RotationFromZ(s.axis)),
                     Scaling({s.radius, s.radius, 1.0}));
    case ShapeKind::Cone:
      return Compose(Translation(s.apex), RotationFromZ(s.axis));
    case ShapeKind::Paraboloid:
      return Compose(Compose(Translation(s.vertex), RotationFromZ(s.axis)),
                     Scaling(Vec3<double>(s.radius)));
    case ShapeKind::Hyperboloid:
      return Compose(Compose(Translation(s.center), RotationFromZ(s.axis)),
                     Scaling({s.radius, s.radius, s.height}));
  }
  return {};
}

// The object with its own transform left out: its free form in its own frame.
ObjectDesc Local(const ObjectDesc& object) {
  ObjectDesc local = object;
  local.transform = {};
  if (object.bounds) {
    // The file's box is in world coordinates: the local box around its corners mapped back.
    const Affine toLocal = Inverse(AffineFromTransform(object.transform));
    Box<double> box{Vec3<double>(Infinity<double>()), Vec3<double>(-Infinity<double>())};
    for (int c = 0; c < 8; ++c) {
      const Vec3<double> corner((c & 1) ? object.bounds->hi.x : object.bounds->lo.x,
                                (c & 2) ? object.bounds->hi.y : object.bounds->lo.y,
                                (c & 4) ? object.bounds->hi.z : object.bounds->lo.z);
      const Vec3<double> p = toLocal(corner);
      box.lo = glm::min(box.lo, p);
      box.hi = glm::max(box.hi, p);
    }
    local.bounds = box;
  }
  return local;
}

}  // namespace

const std::vector<FieldInfo>& Fields() {
  static const std::vector<FieldInfo> fields = {
      {"stick", FieldKind::Stick, {}},
      {"twist", FieldKind::Twist, {"axis", "center", "rate"}},
      {"elastic", FieldKind::Elastic, {"stiffness", "damping"}},
      {"jitter", FieldKind::Jitter, {"amplitude", "scale", "speed", "seed"}},
  };
  return fields;
}

const FieldInfo& FieldInfoOf(FieldKind kind) {
  for (const FieldInfo& f : Fields())
    if (f.kind == kind) return f;
  return Fields().front();
}

std::string ResolveBeside(const std::string& file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  return folder.empty() ? path : (folder / p).lexically_normal().string();
}

Affine ShapePlacement(const ShapeDesc& shape) {
  return Compose(AffineFromTransform(shape.transform), Canonical(shape));
}

AdvectionFrame AdvectionFrameOf(const ObjectDesc& object) {
  const WorldFreeForm w = ObjectInWorld(Local(object));
  if (w.problem != ObjectProblem::None)
    throw ValueError("object '" + object.name + "' has no valid free form to texture");
  AdvectionFrame frame;
  frame.base = w.base;
  frame.perturbations = w.perturbations;
  frame.degree = object.freeform.degree;
  frame.bounds = w.bounds;
  frame.placements.push_back(ShapePlacement(object.freeform.base));
  for (const PerturbationDesc& p : object.freeform.perturbations)
    frame.placements.push_back(ShapePlacement(p.shape));
  if (object.texture) frame.fields = object.texture->fields;
  return frame;
}

ChartSpec ChartSpecOf(const ObjectDesc& object) {
  const TextureDesc& t = *object.texture;
  ChartSpec spec;
  spec.scale = t.repeat;
  switch (t.chart) {
    case ChartChoice::Base: {
      const ShapeDesc& base = object.freeform.base;
      spec.kind = base.kind == ShapeKind::Cylinder ? ChartKind::Cylindrical : ChartKind::Spherical;
      spec.frame = Inverse(ShapePlacement(base));
      return spec;
    }
    case ChartChoice::Planar:
      spec.kind = ChartKind::Planar;
      break;
    case ChartChoice::Spherical:
      spec.kind = ChartKind::Spherical;
      break;
    case ChartChoice::Cylindrical:
      spec.kind = ChartKind::Cylindrical;
      break;
  }
  const Affine axisFrame = RotationFromZ(t.axis);
  spec.frame = Inverse(Compose(Translation(t.center.value_or(Vec3<double>(0.0))), axisFrame));
  spec.centerOnComponent = !t.center && spec.kind != ChartKind::Planar;
  return spec;
}

double SpacingOf(const ObjectDesc& object, const Box<double>& localBounds) {
  if (object.texture && object.texture->spacing) return *object.texture->spacing;
  const Vec3<double> side = localBounds.hi - localBounds.lo;
  return std::max({side.x, side.y, side.z}) / 40.0;
}

struct ClipTextures::Object {
  std::size_t desc;   // index in SceneDesc::objects
  int sceneIndex;     // index in SceneData::objects
  double spacing;
  Advection advection;
};

ClipTextures::ClipTextures(const Clip& clip, int threads) : clip_(&clip) {
  frame_ = int(clip.Frames().first);
  const SceneDesc first = clip.DescriptionAt(double(frame_));
  int sceneIndex = 0;
  for (std::size_t i = 0; i < first.objects.size(); ++i) {
    const ObjectDesc& o = first.objects[i];
    if (o.morph || o.tree || !o.visible) continue;
    if (o.texture) {
      const AdvectionFrame frame = AdvectionFrameOf(o);
      AdvectionSettings settings;
      settings.spacing = SpacingOf(o, frame.bounds);
      settings.threads = threads;
      objects_.push_back(std::make_unique<Object>(
          Object{i, sceneIndex, settings.spacing, Advection(frame, ChartSpecOf(o), settings)}));
    }
    ++sceneIndex;
  }
}

ClipTextures::~ClipTextures() = default;
ClipTextures::ClipTextures(ClipTextures&&) noexcept = default;
ClipTextures& ClipTextures::operator=(ClipTextures&&) noexcept = default;

void ClipTextures::AdvanceTo(int frame) {
  if (frame < frame_) {
    if (frame_ == int(clip_->Frames().first)) return;  // before the first: the seeded samples
    throw ValueError("texture advection is at frame " + std::to_string(frame_) +
                     " and cannot go back to frame " + std::to_string(frame) +
                     ": frames are computed in order");
  }
  while (frame_ < frame) {
    ++frame_;
    if (objects_.empty()) continue;
    const SceneDesc desc = clip_->DescriptionAt(double(frame_));
    for (const std::unique_ptr<Object>& o : objects_) {
      try {
        o->advection.Step(AdvectionFrameOf(desc.objects[o->desc]));
      } catch (const ValueError& e) {
        throw ValueError("frame " + std::to_string(frame_) + ": " + e.what());
      }
    }
  }
}

void ClipTextures::Attach(const SceneDesc& desc, SceneData& scene) const {
  for (const std::unique_ptr<Object>& o : objects_) {
    const ObjectDesc& od = desc.objects[o->desc];
    TexturedObject t;
    t.object = o->sceneIndex;
    t.source = od.texture->source;
    t.mesh = ToTextureMesh(o->advection.Samples(), o->advection.Twins(),
                           AffineFromTransform(od.transform), o->spacing);
    scene.textured.push_back(std::move(t));
  }
}

const SampleSet& ClipTextures::Samples(std::size_t k) const {
  return objects_.at(k)->advection.Samples();
}

SceneData TexturedSceneAt(const Clip& clip, ClipTextures& textures, int frame) {
  SceneData scene = clip.SceneAt(double(frame));
  if (textures.Empty()) return scene;
  textures.AdvanceTo(frame);
  textures.Attach(clip.DescriptionAt(double(frame)), scene);
  return scene;
}

}  // namespace fm
