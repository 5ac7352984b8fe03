#pragma once
// A scene in core terms, on the host: world-space free forms, materials, lights and camera, in
// double precision. Loaders build it; FlatScene turns it into the flat view a kernel reads.
#include <string>
#include <vector>

#include "affine.h"
#include "bounds.h"
#include "scene_view.h"
#include "texture.h"
#include "tree.h"

namespace fm {

struct FreeFormData {
  std::string name;
  Quadric<double> base;
  std::vector<Perturbation<double>> perturbations;
  int degree = 3;
  Box<double> bounds;  // world box containing the solid
  int material = 0;
};

// A function morph (seed §7): the solid of (1 − s)·F_from + s·F_to. At s = 0 and s = 1 it renders
// exactly as `from` and `to` alone; materials blend with the same weight.
struct MorphData {
  std::string name;
  FreeFormData from, to;
  double s = 0.0;
};

// A density-function tree in world coordinates: `nodes` in postfix order (TreeNode::leaf indexes
// `leaves`), transforms already applied to every leaf's coefficients.
struct TreeData {
  std::string name;
  std::vector<TreeNode<double>> nodes;
  std::vector<FreeFormData> leaves;  // each leaf's `bounds` is its own solid's box
  Box<double> bounds;                // world box containing the tree's solid
  int material = 0;
};

struct SceneData {
  int width = 640, height = 480;
  Vec3<double> background{0.0};
  double backgroundAlpha = 0.0;
  CameraView<double> camera;
  std::vector<LightView<double>> lights;
  std::vector<MaterialView<double>> materials;
  std::vector<FreeFormData> objects;  // rendered first, in order
  std::vector<MorphData> morphs;     // then these
  std::vector<TreeData> trees;       // then these
  // Free-form objects coloured by a texture (TexturedObject::object indexes `objects`), at most
  // one entry per object. Geometry is unchanged; the texture pass recolours their pixels.
  std::vector<TexturedObject> textured;
};

// Where a free form's coefficients are expressed (FreeFormView::origin): the centre of its box when
// the box lies far from the world origin for its size, else the world origin, where the
// coefficients stay exactly as given. The centre is rounded to T so that p − origin means the
// same in every precision.
template <class T> Vec3<double> LocalOrigin(const Box<double>& b) {
  if (b.Empty() || !IsFinite(b.lo.x + b.lo.y + b.lo.z + b.hi.x + b.hi.y + b.hi.z)) return {};
  const Vec3<double> centre = 0.5 * (b.lo + b.hi);
  if (glm::length(centre) <= 4.0 * glm::length(b.hi - b.lo)) return {};
  return Vec3<double>(Vec3<T>(centre));
}

// x ↦ Q(x + origin): the quadric in coordinates relative to `origin`.
inline Quadric<double> AboutOrigin(const Quadric<double>& q, Vec3<double> origin) {
  if (origin == Vec3<double>(0.0)) return q;
  return Substitute(q, Affine{Mat3<double>(1.0), origin});
}

// The scene in precision T as flat arrays, and the SceneView over them. Holds the storage the
// view points into, so it must outlive any render that uses the view.
template <class T> class FlatScene {
 public:
  explicit FlatScene(const SceneData& scene) {
    // All perturbations first: the views point into this vector, which must not grow after.
    auto append = [&](const FreeFormData& ff) {
      const Vec3<double> origin = LocalOrigin<T>(ff.bounds);
      for (const Perturbation<double>& p : ff.perturbations) {
        Perturbation<double> local = p;
        local.quadric = AboutOrigin(p.quadric, origin);
        perturbations_.push_back(local.template Cast<T>());
        supports_.push_back(Support(p.quadric));
      }
    };
    for (const FreeFormData& ff : scene.objects) append(ff);
    for (const MorphData& m : scene.morphs) {
      append(m.from);
      append(m.to);
    }
    for (const TreeData& t : scene.trees)
      for (const FreeFormData& leaf : t.leaves) append(leaf);
    std::size_t first = 0;
    auto view = [&](const FreeFormData& ff) {
      const Vec3<double> origin = LocalOrigin<T>(ff.bounds);
      const FreeFormView<T> v{AboutOrigin(ff.base, origin).Cast<T>(),
                              perturbations_.data() + first,
                              int(ff.perturbations.size()),
                              ff.degree,
                              ff.bounds.Cast<T>(),
                              ff.material,
                              Vec3<T>(origin)};
      first += ff.perturbations.size();
      return v;
    };
    for (const FreeFormData& ff : scene.objects) {
      objects_.push_back(view(ff));
      objects_.back().id = int(objects_.size()) - 1;
    }
    for (const MorphData& m : scene.morphs) {
      const FreeFormView<T> from = view(m.from);
      const FreeFormView<T> to = view(m.to);
      const Box<double> box{glm::min(m.from.bounds.lo, m.to.bounds.lo),
                            glm::max(m.from.bounds.hi, m.to.bounds.hi)};
      morphs_.push_back({from, to, T(m.s), box.Cast<T>(), int(objects_.size() + morphs_.size())});
    }
    // Then the trees' nodes and leaves, each tree's in one run; the vectors are sized first so
    // that the views stay valid.
    std::size_t nodeTotal = 0, leafTotal = 0;
    for (const TreeData& t : scene.trees) {
      nodeTotal += t.nodes.size();
      leafTotal += t.leaves.size();
    }
    treeNodes_.reserve(nodeTotal);
    treeLeaves_.reserve(leafTotal);
    for (const TreeData& t : scene.trees) {
      TreeView<T> tv{treeNodes_.data() + treeNodes_.size(), int(t.nodes.size()),
                     treeLeaves_.data() + treeLeaves_.size(), int(t.leaves.size()),
                     t.bounds.Cast<T>(), t.material,
                     int(objects_.size() + morphs_.size() + trees_.size())};
      for (const TreeNode<double>& n : t.nodes) treeNodes_.push_back(n.Cast<T>());
      for (const FreeFormData& leaf : t.leaves) treeLeaves_.push_back(view(leaf));
      trees_.push_back(tv);
    }
    for (const MaterialView<double>& m : scene.materials)
      materials_.push_back({Vec3<T>(m.color), T(m.ambient), T(m.diffuse), T(m.specular),
                            T(m.shininess)});
    for (const LightView<double>& l : scene.lights)
      lights_.push_back({l.kind, Vec3<T>(l.vector), Vec3<T>(l.radiance)});
    view_ = {objects_.data(),       int(objects_.size()), morphs_.data(),
             int(morphs_.size()),   trees_.data(),        int(trees_.size()),
             materials_.data(),     lights_.data(),       int(lights_.size()),
             scene.camera.Cast<T>(), Vec3<T>(scene.background), T(scene.backgroundAlpha)};
  }
  FlatScene(const FlatScene&) = delete;
  FlatScene& operator=(const FlatScene&) = delete;

  const SceneView<T>& View() const { return view_; }

  // The box of {Q >= 0} of a perturbation of this scene's view: where it can contribute.
  const Box<T>& SupportOf(const Perturbation<T>* p) const {
    return supports_[std::size_t(p - perturbations_.data())];
  }
  std::size_t PerturbationCount() const { return perturbations_.size(); }

 private:
  static Box<T> Support(const Quadric<double>& q) {
    const QuadricSetBounds b = BoundsOfQuadricSet(q);
    const T inf = Infinity<T>();
    if (b.kind == QuadricSetKind::Empty) return {Vec3<T>(inf), Vec3<T>(-inf)};
    if (b.kind == QuadricSetKind::Unbounded) return {Vec3<T>(-inf), Vec3<T>(inf)};
    return b.box.Cast<T>();
  }

  std::vector<Perturbation<T>> perturbations_;
  std::vector<Box<T>> supports_;  // parallel to perturbations_
  std::vector<FreeFormView<T>> objects_;
  std::vector<MorphView<T>> morphs_;
  std::vector<TreeNode<T>> treeNodes_;
  std::vector<FreeFormView<T>> treeLeaves_;
  std::vector<TreeView<T>> trees_;
  std::vector<MaterialView<T>> materials_;
  std::vector<LightView<T>> lights_;
  SceneView<T> view_;
};

}  // namespace fm
