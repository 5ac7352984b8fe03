#include "anim/scene_build.h"

#include <string>

#include "core/bounds.h"
#include "core/camera.h"
#include "core/shapes.h"

namespace fm {
namespace {

bool AllFinite(const Quadric<double>& q) {
  for (double c : q.c)
    if (!IsFinite(c)) return false;
  return true;
}

bool AllFinite(Vec3<double> v) { return IsFinite(v.x) && IsFinite(v.y) && IsFinite(v.z); }

// The shape in its own frame, before its transform.
Quadric<double> LocalQuadric(const ShapeDesc& s) {
  switch (s.kind) {
    case ShapeKind::Quadric:
      break;
    case ShapeKind::Sphere:
      return SphereQuadric(s.center, s.radius);
    case ShapeKind::Ellipsoid:
      return EllipsoidQuadric(s.center, s.radii);
    case ShapeKind::Plane:
      return PlaneQuadric(s.normal, s.offset);
    case ShapeKind::Cylinder:
      return CylinderQuadric(s.center, s.axis, s.radius);
    case ShapeKind::Cone:
      return ConeQuadric(s.apex, s.axis, s.angleDegrees);
    case ShapeKind::Paraboloid:
      return ParaboloidQuadric(s.vertex, s.axis, s.radius);
    case ShapeKind::Hyperboloid:
      return HyperboloidQuadric(s.center, s.axis, s.radius, s.height, s.sheets);
  }
  Quadric<double> q;
  for (int i = 0; i < kQuadricCoeffs; ++i) q.c[i] = s.coefficients[i];
  return q;
}

MaterialView<double> ToView(const MaterialDesc& m) {
  return {m.color, m.ambient, m.diffuse, m.specular, m.shininess};
}

}  // namespace

Affine AffineFromTransform(const TransformDesc& t) {
  return AffineFromTrs(t.translate, t.rotateDegrees, t.scale);
}

Quadric<double> ShapeQuadric(const ShapeDesc& shape) {
  return ToWorld(LocalQuadric(shape), AffineFromTransform(shape.transform));
}

WorldFreeForm ObjectInWorld(const ObjectDesc& object) {
  WorldFreeForm w;
  const Affine worldFromObject = AffineFromTransform(object.transform);
  // One composed map per quadric, so each is substituted once.
  auto toWorld = [&](const ShapeDesc& s) {
    return ToWorld(LocalQuadric(s), Compose(worldFromObject, AffineFromTransform(s.transform)));
  };
  w.base = toWorld(object.freeform.base);
  bool finite = AllFinite(w.base);
  for (const PerturbationDesc& p : object.freeform.perturbations) {
    w.perturbations.push_back({toWorld(p.shape), p.factor});
    finite = finite && AllFinite(w.perturbations.back().quadric);
  }
  if (!finite) {
    w.problem = ObjectProblem::NotFinite;
    return w;
  }
  std::optional<Box<double>> automatic = AutomaticBounds(w.base, w.perturbations);
  // A box too large for a double says nothing more than no box.
  if (automatic && !automatic->Empty() && !(AllFinite(automatic->lo) && AllFinite(automatic->hi)))
    automatic.reset();
  if (automatic && automatic->Empty()) {
    w.problem = ObjectProblem::Empty;
    return w;
  }
  if (!automatic && !object.bounds) {
    w.problem = ObjectProblem::Unbounded;
    return w;
  }
  if (!automatic) {
    w.bounds = *object.bounds;
  } else if (!object.bounds) {
    w.bounds = *automatic;
  } else {
    w.bounds = {glm::max(automatic->lo, object.bounds->lo),
                glm::min(automatic->hi, object.bounds->hi)};
    if (w.bounds.Empty()) w.problem = ObjectProblem::OutOfBounds;
  }
  return w;
}

CameraProblem CheckCamera(const CameraDesc& camera) {
  const Vec3<double> forward = camera.lookAt - camera.position;
  const double length = glm::length(forward);
  if (!(length > 0.0) || !IsFinite(length)) return CameraProblem::NoViewDirection;
  const double upLength = glm::length(camera.up);
  if (!(upLength > 0.0) || !IsFinite(upLength)) return CameraProblem::UpParallel;
  const double sine = glm::length(glm::cross(forward / length, camera.up / upLength));
  return sine < 1e-9 ? CameraProblem::UpParallel : CameraProblem::None;
}

SceneData BuildScene(const SceneDesc& desc) {
  SceneData scene;
  scene.width = desc.image.width;
  scene.height = desc.image.height;
  scene.background = desc.background;
  scene.backgroundAlpha = desc.backgroundAlpha;

  if (CheckCamera(desc.camera) != CameraProblem::None)
    throw ValueError(
        "the camera has no frame: look_at equals position or up is parallel to the "
        "view direction");
  const CameraDesc& c = desc.camera;
  scene.camera = MakeCamera(c.position, c.lookAt, c.up, c.projection == Projection::Orthographic,
                            c.fovYDegrees, c.height, desc.image.width, desc.image.height);

  for (const LightDesc& l : desc.lights) {
    const Vec3<double> vector =
        l.kind == LightKind::Directional ? glm::normalize(l.direction) : l.position;
    scene.lights.push_back({l.kind, vector, l.color * l.intensity});
  }

  // Named materials first, in file order; then one entry per object that has its own.
  for (const NamedMaterialDesc& m : desc.materials) scene.materials.push_back(ToView(m.material));

  // Every free form is built, hidden ones too: a morph may blend them.
  std::vector<FreeFormData> built(desc.objects.size());
  for (std::size_t i = 0; i < desc.objects.size(); ++i) {
    const ObjectDesc& object = desc.objects[i];
    if (object.morph) continue;
    FreeFormData& ff = built[i];
    ff.name = object.name;
    ff.degree = object.freeform.degree;
    if (object.materialName.empty()) {
      ff.material = int(scene.materials.size());
      scene.materials.push_back(ToView(object.material));
    } else {
      ff.material = -1;
      for (std::size_t m = 0; m < desc.materials.size(); ++m)
        if (desc.materials[m].name == object.materialName) ff.material = int(m);
      if (ff.material < 0)
        throw ValueError("object '" + object.name + "': material '" + object.materialName +
                         "' is not defined");
    }
    WorldFreeForm w = ObjectInWorld(object);
    switch (w.problem) {
      case ObjectProblem::None:
        break;
      case ObjectProblem::NotFinite:
        throw ValueError("object '" + object.name + "': its world coefficients overflow");
      case ObjectProblem::Unbounded:
        throw ValueError("object '" + object.name + "' is unbounded and has no bounds");
      case ObjectProblem::Empty:
        throw ValueError("object '" + object.name + "' is empty");
      case ObjectProblem::OutOfBounds:
        throw ValueError("object '" + object.name + "': its bounds miss the solid");
    }
    ff.base = w.base;
    ff.perturbations = std::move(w.perturbations);
    ff.bounds = w.bounds;
  }
  auto freeFormNamed = [&](const std::string& morph,
                           const std::string& name) -> const FreeFormData& {
    for (std::size_t i = 0; i < desc.objects.size(); ++i)
      if (desc.objects[i].name == name && !desc.objects[i].morph) return built[i];
    throw ValueError("morph '" + morph + "': there is no free-form object named '" + name + "'");
  };
  for (std::size_t i = 0; i < desc.objects.size(); ++i) {
    const ObjectDesc& object = desc.objects[i];
    if (!object.visible) continue;
    if (!object.morph) {
      scene.objects.push_back(built[i]);
      continue;
    }
    const MorphDesc& m = *object.morph;
    if (!(m.s >= 0.0 && m.s <= 1.0))
      throw ValueError("morph '" + object.name + "': s must be in [0, 1]");
    scene.morphs.push_back(
        {object.name, freeFormNamed(object.name, m.from), freeFormNamed(object.name, m.to), m.s});
  }
  return scene;
}

}  // namespace fm
