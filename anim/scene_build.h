#pragma once
// Description structs to core's world-space SceneData. The loader runs the checks below on
// every object and camera it reads, so building a loaded scene never fails.
#include <optional>
#include <vector>

#include "anim/scene_desc.h"
#include "core/affine.h"
#include "core/scene.h"

namespace fm {

// translate · rotate · scale as an affine map from the local frame to the enclosing one.
Affine AffineFromTransform(const TransformDesc& t);

// The shape's quadric in its enclosing frame (its own transform applied).
Quadric<double> ShapeQuadric(const ShapeDesc& shape);

enum class ObjectProblem {
  None,
  NotFinite,   // a world coefficient overflowed (extreme translate, rotate or scale)
  Unbounded,   // no automatic box and no box from the file
  Empty,       // nothing is solid: the base is negative everywhere and nothing adds material
  OutOfBounds  // the file's box misses the solid's automatic box
};

// An object's free form in world coordinates. `bounds` is the automatic box intersected with
// the file's one; valid when problem == None.
struct WorldFreeForm {
  Quadric<double> base;
  std::vector<Perturbation<double>> perturbations;
  Box<double> bounds;
  ObjectProblem problem = ObjectProblem::None;
};

WorldFreeForm ObjectInWorld(const ObjectDesc& object);

// A tree's size as core counts it: postfix nodes (each leaf, and each operator applied: an n-ary
// fold applies its operator n - 1 times), leaves, and levels below the root (every node counts,
// transform nodes too, so that the operands pending at once stay within kMaxTreeStack).
struct TreeSize {
  int nodes = 0;
  int leaves = 0;
  int depth = 0;
};

TreeSize SizeOfTree(const TreeNodeDesc& root);

// A tree object in world coordinates: every leaf's coefficients with the object's transform, the
// transform nodes above the leaf and (an `object` leaf) the named object's own transform composed
// and substituted once. `bounds` is TreeBounds intersected with the file's box; valid when
// problem == None.
struct WorldTree {
  std::vector<TreeNode<double>> nodes;   // postfix
  std::vector<FreeFormData> leaves;      // each with its own automatic box (all space when none)
  std::optional<Box<double>> automatic;  // TreeBounds; nothing: unbounded
  Box<double> bounds;
  ObjectProblem problem = ObjectProblem::None;
};

// Throws ValueError for a tree the loader would have refused: an `object` leaf naming no free-form
// object, a wrong number of operands, a parameter out of its range, or a tree beyond core's limits.
WorldTree TreeInWorld(const SceneDesc& scene, const ObjectDesc& object);

enum class CameraProblem {
  None,
  NoViewDirection,  // look_at == position, or their difference overflows
  UpParallel        // |normalize(forward) × normalize(up)| < 1e-9 (up zero included)
};

CameraProblem CheckCamera(const CameraDesc& camera);

// Visible free forms go to `objects` in file order, visible morphs to `morphs` and visible trees to
// `trees`; each side of a morph is the world-space free form of the object it names (hidden or
// not), with its material, and each leaf of a tree has the tree's material. Materials: the named
// ones first, then one per free form or tree with its own (hidden ones included).
// Throws ValueError for a description the loader would have rejected: an object with a problem
// above, a camera without a frame, a material name that `materials` does not define, a morph
// naming no free form, s outside [0, 1], or a tree TreeInWorld refuses.
SceneData BuildScene(const SceneDesc& desc);

}  // namespace fm
