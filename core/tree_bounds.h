#pragma once
// A box around a density-function tree's solid (MATH.md §3, §5), from its leaves' quadrics and
// how far each operator can reach beyond its operands' solids.
#include <optional>
#include <vector>

#include "box.h"
#include "scene.h"
#include "tree.h"

namespace fm {

// A box containing {root >= 0} of the tree `postfix` (TreeNode::leaf indexes `leaves`, whose
// coefficients are world-space), or nothing when no box follows: a leaf that the operators keep
// is not bounded by ellipsoids, or an operator adds material everywhere. An empty box: the solid
// is provably empty.
//
// The box of {node >= -c} is computed from the root down, c = 0 at the root: a leaf's is the
// automatic box of its free form with the base's constant raised by c, an operator's follows from
// its operands' boxes at the offsets ReachOf gives (their hull, their intersection, or the first
// alone). An unbounded operand of an intersection leaves the other's box; of anything else, no box.
// Throws ValueError when `postfix` is not one tree (an operator short of operands, a leaf index
// out of range, several roots).
std::optional<Box<double>> TreeBounds(const std::vector<TreeNode<double>>& postfix,
                                      const std::vector<FreeFormData>& leaves);

}  // namespace fm
