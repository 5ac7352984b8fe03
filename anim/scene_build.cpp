#include "anim/scene_build.h"

#include <algorithm>
#include <string>

#include "anim/blend_table.h"
#include "core/bounds.h"
#include "core/camera.h"
#include "core/shapes.h"
#include "core/tree_bounds.h"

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

bool AllFinite(const Box<double>& b) { return AllFinite(b.lo) && AllFinite(b.hi); }

// The free form's quadrics in world coordinates, one composed map per quadric so that each is
// substituted once. False when a coefficient overflows.
bool FreeFormToWorld(const FreeFormDesc& ff, const Affine& worldFromLocal, Quadric<double>& base,
                     std::vector<Perturbation<double>>& perturbations) {
  auto toWorld = [&](const ShapeDesc& s) {
    return ToWorld(LocalQuadric(s), Compose(worldFromLocal, AffineFromTransform(s.transform)));
  };
  base = toWorld(ff.base);
  bool finite = AllFinite(base);
  perturbations.clear();
  for (const PerturbationDesc& p : ff.perturbations) {
    perturbations.push_back({toWorld(p.shape), p.factor});
    finite = finite && AllFinite(perturbations.back().quadric);
  }
  return finite;
}

// A box too large for a double says nothing more than no box.
std::optional<Box<double>> Finite(std::optional<Box<double>> box) {
  if (box && !box->Empty() && !AllFinite(*box)) box.reset();
  return box;
}

// The automatic box intersected with the file's, as for free forms and trees alike.
ObjectProblem CombineBounds(const std::optional<Box<double>>& automatic,
                            const std::optional<Box<double>>& file, Box<double>& out) {
  if (automatic && automatic->Empty()) return ObjectProblem::Empty;
  if (!automatic && !file) return ObjectProblem::Unbounded;
  if (!automatic) {
    out = *file;
  } else if (!file) {
    out = *automatic;
  } else {
    out = {glm::max(automatic->lo, file->lo), glm::min(automatic->hi, file->hi)};
    if (out.Empty()) return ObjectProblem::OutOfBounds;
  }
  return ObjectProblem::None;
}

// Flattens a tree description into core's postfix list, leaf by leaf in world coordinates.
class TreeBuilder {
 public:
  TreeBuilder(const SceneDesc& scene, const ObjectDesc& object, WorldTree& out)
      : scene_(scene), object_(object), out_(out) {}

  // False when a leaf's coefficients overflow.
  bool Node(const TreeNodeDesc& n, const Affine& worldFromNode, const std::string& path) {
    switch (n.kind) {
      case TreeKind::FreeForm:
        return Leaf(n.freeform, worldFromNode, object_.name + "." + path);
      case TreeKind::Object: {
        const auto named = std::find_if(
            scene_.objects.begin(), scene_.objects.end(),
            [&](const ObjectDesc& o) { return o.name == n.object && !o.morph && !o.tree; });
        if (named == scene_.objects.end())
          Fail("there is no free-form object named '" + n.object + "'");
        return Leaf(named->freeform, Compose(worldFromNode, AffineFromTransform(named->transform)),
                    named->name);
      }
      case TreeKind::Transform:
        if (n.operands.size() != 1) Fail("a transform node takes 1 operand");
        return Node(n.operands[0], Compose(worldFromNode, AffineFromTransform(n.transform)),
                    path + ".of");
      case TreeKind::Union:
        return Fold(n, {NodeOp::Union, {}}, worldFromNode, path + ".union", "a union", false);
      case TreeKind::Intersection:
        return Fold(n, {NodeOp::Intersection, {}}, worldFromNode, path + ".intersection",
                    "an intersection", false);
      case TreeKind::Subtraction:
        return Fold(n, {NodeOp::Subtraction, {}}, worldFromNode, path + ".subtraction",
                    "a subtraction", true);
      case TreeKind::Morph: {
        if (n.operands.size() != 2) Fail("a morph node takes from and to");
        if (!(n.s >= 0.0 && n.s <= 1.0)) Fail("s must be in [0, 1]");
        const bool fromFinite = Node(n.operands[0], worldFromNode, path + ".morph.from");
        const bool toFinite = Node(n.operands[1], worldFromNode, path + ".morph.to");
        out_.nodes.push_back({{NodeOp::Morph, {n.s, 0.0, 0.0}}, -1});
        return fromFinite && toFinite;
      }
      case TreeKind::Blend: {
        const BlendInfo* info = BlendInfoOf(n.blend);
        if (!info) Fail("a blend node names an operator that is not a blend");
        BlendOp<double> op{n.blend, {0.0, 0.0, 0.0}};
        for (std::size_t i = 0; i < info->params.size(); ++i) {
          const BlendParamInfo& p = info->params[i];
          if (!IsFinite(n.params[i]) || (p.ok && !p.ok(n.params[i])))
            Fail(std::string(info->name) + ": " +
                 (p.rule.empty() ? std::string(p.name) + " must be finite" : std::string(p.rule)));
          op.p[i] = n.params[i];
        }
        return Fold(n, op, worldFromNode, path + ".of", "a blend", false);
      }
    }
    return true;
  }

 private:
  [[noreturn]] void Fail(const std::string& message) const {
    throw ValueError("tree '" + object_.name + "': " + message);
  }

  bool Leaf(const FreeFormDesc& ff, const Affine& worldFromLocal, const std::string& name) {
    FreeFormData leaf;
    leaf.name = name;
    leaf.degree = ff.degree;
    const bool finite = FreeFormToWorld(ff, worldFromLocal, leaf.base, leaf.perturbations);
    const std::optional<Box<double>> box =
        finite ? Finite(AutomaticBounds(leaf.base, leaf.perturbations)) : std::nullopt;
    const double inf = Infinity<double>();
    leaf.bounds = box ? *box : Box<double>{Vec3<double>(-inf), Vec3<double>(inf)};
    out_.nodes.push_back({{NodeOp::Leaf, {0.0, 0.0, 0.0}}, int(out_.leaves.size())});
    out_.leaves.push_back(std::move(leaf));
    return finite;
  }

  // (((a op b) op c) ...): the operands left to right, the operator after each but the first.
  bool Fold(const TreeNodeDesc& n, const BlendOp<double>& op, const Affine& worldFromNode,
            const std::string& path, const char* what, bool exactlyTwo) {
    if (exactlyTwo ? n.operands.size() != 2 : n.operands.size() < 2)
      Fail(std::string(what) + " node takes " + (exactlyTwo ? "exactly 2" : "at least 2") +
           " operands, not " + std::to_string(n.operands.size()));
    bool finite = true;
    for (std::size_t i = 0; i < n.operands.size(); ++i) {
      finite = Node(n.operands[i], worldFromNode, path + "[" + std::to_string(i) + "]") && finite;
      if (i > 0) out_.nodes.push_back({op, -1});
    }
    return finite;
  }

  const SceneDesc& scene_;
  const ObjectDesc& object_;
  WorldTree& out_;
};

void Measure(const TreeNodeDesc& n, int depth, TreeSize& size) {
  size.depth = std::max(size.depth, depth);
  switch (n.kind) {
    case TreeKind::FreeForm:
    case TreeKind::Object:
      ++size.nodes;
      ++size.leaves;
      return;
    case TreeKind::Transform:
      break;
    default:
      if (!n.operands.empty()) size.nodes += int(n.operands.size()) - 1;
      break;
  }
  for (const TreeNodeDesc& o : n.operands) Measure(o, depth + 1, size);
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
  if (!FreeFormToWorld(object.freeform, AffineFromTransform(object.transform), w.base,
                       w.perturbations)) {
    w.problem = ObjectProblem::NotFinite;
    return w;
  }
  w.problem =
      CombineBounds(Finite(AutomaticBounds(w.base, w.perturbations)), object.bounds, w.bounds);
  return w;
}

TreeSize SizeOfTree(const TreeNodeDesc& root) {
  TreeSize size;
  Measure(root, 0, size);
  return size;
}

WorldTree TreeInWorld(const SceneDesc& scene, const ObjectDesc& object) {
  if (!object.tree) throw ValueError("object '" + object.name + "' is not a tree");
  const TreeSize size = SizeOfTree(*object.tree);
  if (size.nodes > kMaxTreeNodes || size.leaves > kMaxTreeLeaves || size.depth >= kMaxTreeStack)
    throw ValueError("tree '" + object.name + "' exceeds the limits of " +
                     std::to_string(kMaxTreeNodes) + " nodes, " + std::to_string(kMaxTreeLeaves) +
                     " leaves and " + std::to_string(kMaxTreeStack - 1) + " levels");
  WorldTree w;
  TreeBuilder builder(scene, object, w);
  if (!builder.Node(*object.tree, AffineFromTransform(object.transform), "tree")) {
    w.problem = ObjectProblem::NotFinite;
    return w;
  }
  w.automatic = Finite(TreeBounds(w.nodes, w.leaves));
  w.problem = CombineBounds(w.automatic, object.bounds, w.bounds);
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

  auto materialOf = [&](const ObjectDesc& object) {
    if (object.materialName.empty()) {
      scene.materials.push_back(ToView(object.material));
      return int(scene.materials.size()) - 1;
    }
    for (std::size_t m = 0; m < desc.materials.size(); ++m)
      if (desc.materials[m].name == object.materialName) return int(m);
    throw ValueError("object '" + object.name + "': material '" + object.materialName +
                     "' is not defined");
  };
  auto refuse = [](const ObjectDesc& object, ObjectProblem problem) {
    switch (problem) {
      case ObjectProblem::None:
        return;
      case ObjectProblem::NotFinite:
        throw ValueError("object '" + object.name + "': its world coefficients overflow");
      case ObjectProblem::Unbounded:
        throw ValueError("object '" + object.name + "' is unbounded and has no bounds");
      case ObjectProblem::Empty:
        throw ValueError("object '" + object.name + "' is empty");
      case ObjectProblem::OutOfBounds:
        throw ValueError("object '" + object.name + "': its bounds miss the solid");
    }
  };

  // Every free form and tree is built, hidden ones too: a morph may blend the free forms, and
  // either may fail to build.
  std::vector<FreeFormData> built(desc.objects.size());
  std::vector<TreeData> trees(desc.objects.size());
  for (std::size_t i = 0; i < desc.objects.size(); ++i) {
    const ObjectDesc& object = desc.objects[i];
    if (object.morph) continue;
    if (object.tree) {
      TreeData& t = trees[i];
      t.name = object.name;
      t.material = materialOf(object);
      WorldTree w = TreeInWorld(desc, object);
      refuse(object, w.problem);
      t.nodes = std::move(w.nodes);
      t.leaves = std::move(w.leaves);
      for (FreeFormData& leaf : t.leaves) leaf.material = t.material;
      t.bounds = w.bounds;
      continue;
    }
    FreeFormData& ff = built[i];
    ff.name = object.name;
    ff.degree = object.freeform.degree;
    ff.material = materialOf(object);
    WorldFreeForm w = ObjectInWorld(object);
    refuse(object, w.problem);
    ff.base = w.base;
    ff.perturbations = std::move(w.perturbations);
    ff.bounds = w.bounds;
  }
  auto freeFormNamed = [&](const std::string& morph,
                           const std::string& name) -> const FreeFormData& {
    for (std::size_t i = 0; i < desc.objects.size(); ++i)
      if (desc.objects[i].name == name && !desc.objects[i].morph && !desc.objects[i].tree)
        return built[i];
    throw ValueError("morph '" + morph + "': there is no free-form object named '" + name + "'");
  };
  for (std::size_t i = 0; i < desc.objects.size(); ++i) {
    const ObjectDesc& object = desc.objects[i];
    if (!object.visible) continue;
    if (object.tree) {
      scene.trees.push_back(std::move(trees[i]));
      continue;
    }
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
