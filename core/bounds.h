#pragma once
// Automatic bounding boxes (MATH.md §3): outside every positive perturbation F' <= F, so the solid
// lies inside {F >= 0} ∪ ⋃_{f_i > 0} {Q_i >= 0}.
#include <optional>
#include <span>

#include "box.h"
#include "free_form.h"

namespace fm {

enum class QuadricSetKind { Empty, Bounded, Unbounded };

struct QuadricSetBounds {
  QuadricSetKind kind;
  Box<double> box;  // valid when kind == Bounded
};

// Tight axis-aligned box of {Q >= 0}. Bounded exactly when A is negative definite: then
// Q(p) = (p-c)ᵀA(p-c) + Q(c), c = -½A⁻¹L, and the half extent along axis i is
// sqrt(Q(c) · ((-A)⁻¹)_ii).
QuadricSetBounds BoundsOfQuadricSet(const Quadric<double>& q);

// The box of the free form's solid, or nothing when the solid may be unbounded (then the scene
// must give one). An empty solid gives an empty box.
std::optional<Box<double>> AutomaticBounds(const Quadric<double>& base,
                                           std::span<const Perturbation<double>> perturbations);

}  // namespace fm
