#pragma once
// Per-region pruning (MATH.md §3, §6): over the slab of space that a block of pixels' rays cross
// inside an object's box, interval bounds decide what each ray can meet. A perturbation negative
// over the slab is dropped, one positive over it loses its max, a blend decided to one side
// collapses to that side, and an object negative over the whole slab is absent. Each decision is
// exact along those rays, so the pruned object gives the same values, bit for bit, as the whole
// one: only what is evaluated changes.
#include "camera.h"
#include "interval.h"
#include "morph.h"
#include "tile_cull.h"
#include "tree.h"

namespace fm {

// The box of the points pos + z·dir(x, y) with (x, y) in the pixel rectangle's continuous extent
// (pixel centres lie strictly inside it) and depth z along the view axis in [z0, z1] (z0 >= 0).
// For fixed z the set is linear in (x, y) and its corners move linearly in z, so it is the hull
// of its eight corners.
template <class T>
FM_CPU_GPU inline Box<T> FrustumBox(const CameraView<T>& cam, PixelRect rect, T z0, T z1) {
  const T w = T(cam.width), h = T(cam.height);
  Box<T> box{Vec3<T>(Infinity<T>()), Vec3<T>(-Infinity<T>())};
  for (int corner = 0; corner < 8; ++corner) {
    const T x = T((corner & 1) ? rect.x1 : rect.x0);
    const T y = T((corner & 2) ? rect.y1 : rect.y0);
    const T z = (corner & 4) ? z1 : z0;
    const T u = (T(2) * x / w - T(1)) * (w / h);
    const T v = T(1) - T(2) * y / h;
    Vec3<T> p;
    if (cam.orthographic) {
      p = cam.position + (u * cam.halfHeight) * cam.right + (v * cam.halfHeight) * cam.up +
          z * cam.forward;
    } else {
      p = cam.position +
          z * (cam.forward + (u * cam.tanHalfFovY) * cam.right + (v * cam.tanHalfFovY) * cam.up);
    }
    box.lo = glm::min(box.lo, p);
    box.hi = glm::max(box.hi, p);
  }
  // Rounding of the corners: a relative margin far above the few ulps the arithmetic loses.
  const Vec3<T> margin = T(64) * Epsilon<T>() *
                         (glm::abs(box.lo) + glm::abs(box.hi) + glm::abs(cam.position) + T(1));
  return {box.lo - margin, box.hi + margin};
}

// The depth range along the view axis of `bounds`, clamped to the front of the camera; false
// when the box is wholly behind it.
template <class T>
FM_CPU_GPU inline bool DepthRange(const CameraView<T>& cam, const Box<T>& bounds, T& z0, T& z1) {
  z0 = Infinity<T>();
  z1 = -Infinity<T>();
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3<T> p((corner & 1) ? bounds.hi.x : bounds.lo.x,
                    (corner & 2) ? bounds.hi.y : bounds.lo.y,
                    (corner & 4) ? bounds.hi.z : bounds.lo.z);
    const T z = glm::dot(p - cam.position, cam.forward);
    z0 = Min(z0, z);
    z1 = Max(z1, z);
  }
  z0 = Max(z0, T(0));
  return z1 >= z0;
}

// Depth slabs the emptiness test splits an object's range into: a thin surface seen at a slant
// fills a single slab's box far less than the whole frustum's.
inline constexpr int kDepthSlabs = 4;

template <class T> struct CellSlabs {
  Box<T> whole;             // every point of the cell's rays inside the object's box
  Box<T> part[kDepthSlabs];  // the same, cut into depth slabs
  int count = 0;            // 0: the cell's rays miss the box
};

template <class T>
FM_CPU_GPU inline CellSlabs<T> SlabsOf(const CameraView<T>& cam, const Box<T>& bounds,
                                       PixelRect rect) {
  CellSlabs<T> s;
  T z0, z1;
  if (bounds.Empty() || !DepthRange(cam, bounds, z0, z1)) return s;
  auto clip = [&](const Box<T>& b) {
    return Box<T>{glm::max(b.lo, bounds.lo), glm::min(b.hi, bounds.hi)};
  };
  s.whole = clip(FrustumBox(cam, rect, z0, z1));
  if (s.whole.Empty()) return s;
  if (!(IsFinite(z1 - z0))) {  // an unbounded box: no slabs to cut
    s.part[0] = s.whole;
    s.count = 1;
    return s;
  }
  for (int k = 0; k < kDepthSlabs; ++k) {
    const T a = z0 + (z1 - z0) * (T(k) / T(kDepthSlabs));
    const T b = k + 1 == kDepthSlabs ? z1 : z0 + (z1 - z0) * (T(k + 1) / T(kDepthSlabs));
    const Box<T> part = clip(FrustumBox(cam, rect, a, b));
    if (!part.Empty()) s.part[s.count++] = part;
  }
  return s;
}

// An upper bound on |each term| of the quadric over the box, summed: the scale of its rounding.
template <class T>
FM_CPU_GPU inline T QuadricMagnitude(const Quadric<T>& q, const Box<T>& b) {
  const Vec3<T> m = glm::max(glm::abs(b.lo), glm::abs(b.hi));
  const T* c = q.c;
  return Abs(c[kXX]) * m.x * m.x + Abs(c[kYY]) * m.y * m.y + Abs(c[kZZ]) * m.z * m.z +
         Abs(c[kXY]) * m.x * m.y + Abs(c[kXZ]) * m.x * m.z + Abs(c[kYZ]) * m.y * m.z +
         Abs(c[kX]) * m.x + Abs(c[kY]) * m.y + Abs(c[kZ]) * m.z + Abs(c[k0]);
}

// The sign Q keeps over the box, with a margin of many roundings so that Q evaluated at any
// point of it, as the kernels evaluate it, has that sign too: -1, +1, or 0 when undecided.
template <class T> FM_CPU_GPU inline int QuadricSign(const Quadric<T>& q, const Box<T>& b) {
  const Interval<T> r = QuadricRange(q, b);
  const T margin = T(64) * Epsilon<T>() * QuadricMagnitude(q, b);
  if (r.maybeNaN || !IsFinite(margin)) return 0;
  if (r.hi < -margin) return -1;
  if (r.lo > margin) return 1;
  return 0;
}

// The free form as the cell's rays see it: the perturbations that can be active there, in their
// order (sums keep their rounding), written to `out`. `supports[i]` is the box of {Q_i >= 0}.
template <class T>
FM_CPU_GPU inline FreeFormView<T> PruneFreeForm(const FreeFormView<T>& ff, const Box<T>* supports,
                                                const CameraView<T>& cam, PixelRect rect,
                                                const Box<T>& slab, Perturbation<T>* out) {
  FreeFormView<T> r = ff;
  r.perturbations = out;
  r.perturbationCount = 0;
  const Box<T> local = LocalBox(slab, ff.origin);
  for (int i = 0; i < ff.perturbationCount; ++i) {
    if (!BoxMayCoverPixels(cam, supports[i], rect)) continue;
    const int sign = QuadricSign(ff.perturbations[i].quadric, local);
    if (sign < 0) continue;
    Perturbation<T> p = ff.perturbations[i];
    p.positive = p.positive || sign > 0;
    out[r.perturbationCount++] = p;
  }
  return r;
}

template <class T>
FM_CPU_GPU inline Interval<T> RangeOver(const FreeFormView<T>& ff, const Box<T>& b) {
  return FreeFormRange(ff, b);
}

template <class T> FM_CPU_GPU inline Interval<T> RangeOver(const MorphView<T>& m, const Box<T>& b) {
  if (m.s == T(0)) return FreeFormRange(m.from, b);
  if (m.s == T(1)) return FreeFormRange(m.to, b);
  return (T(1) - m.s) * FreeFormRange(m.from, b) + m.s * FreeFormRange(m.to, b);
}

template <class T> FM_CPU_GPU inline Interval<T> RangeOver(const TreeView<T>& t, const Box<T>& b) {
  return TreeRange(t, b);
}

// Whether the object may be >= 0 somewhere in the slabs: false is a proof that the cell's rays
// never enter it.
template <class T, class Object>
FM_CPU_GPU inline bool MayMeet(const Object& object, const CellSlabs<T>& slabs) {
  for (int k = 0; k < slabs.count; ++k) {
    const Interval<T> r = RangeOver(object, slabs.part[k]);
    if (r.maybeNaN || r.hi >= T(0)) return true;
  }
  return false;
}

// A range widened by many roundings of its magnitude: a decision taken on it holds for the values
// the kernels compute, not only for the exact ones.
template <class T> FM_CPU_GPU inline Interval<T> Widened(Interval<T> r) {
  const T m = T(1024) * Epsilon<T>() * (Abs(r.lo) + Abs(r.hi));
  return {r.lo - m, r.hi + m, r.maybeNaN};
}

// The tree as the cell's rays see it, written to `nodes` and `leaves` (perturbations to
// `perturbations`, `used` of them taken so far): leaves pruned as free forms, and every operator
// decided to one side over the slab replaced by that side's subtree (a decided subtraction keeps
// -b as Negate). `leafSupports[i]` are the support boxes of leaf i's perturbations.
template <class T>
FM_CPU_GPU inline TreeView<T> PruneTree(const TreeView<T>& tree, const Box<T>* const* leafSupports,
                                        const CameraView<T>& cam, PixelRect rect,
                                        const Box<T>& slab, TreeNode<T>* nodes,
                                        FreeFormView<T>* leaves, Perturbation<T>* perturbations,
                                        int& used) {
  for (int i = 0; i < tree.leafCount; ++i) {
    leaves[i] =
        PruneFreeForm(tree.leaves[i], leafSupports[i], cam, rect, slab, perturbations + used);
    used += leaves[i].perturbationCount;
  }
  // Per node: its range over the slab, its operands' node indices, the side it is decided to.
  Interval<T> range[kMaxTreeNodes];
  int first[kMaxTreeNodes], second[kMaxTreeNodes];
  Side side[kMaxTreeNodes];
  int stack[kMaxTreeStack];
  int top = 0;
  for (int n = 0; n < tree.nodeCount; ++n) {
    const TreeNode<T>& node = tree.nodes[n];
    const int arity = Arity(node.op.op);
    side[n] = Side::Both;
    if (arity == 0) {
      range[n] = FreeFormRange(leaves[node.leaf], slab);
      first[n] = second[n] = -1;
    } else if (arity == 1) {
      first[n] = stack[--top];
      second[n] = -1;
      range[n] = BlendRange(node.op, range[first[n]], range[first[n]]);
    } else {
      second[n] = stack[--top];
      first[n] = stack[--top];
      const Interval<T> a = range[first[n]], b = range[second[n]];
      range[n] = BlendRange(node.op, a, b);
      side[n] = BlendDecided(node.op, Widened(a), Widened(b));
    }
    stack[top++] = n;
  }
  // Which nodes the pruned tree keeps: from the root down, a decided node passes its place to the
  // side it keeps. Postfix order survives the removal of whole subtrees.
  bool live[kMaxTreeNodes];
  for (int n = 0; n < tree.nodeCount; ++n) live[n] = false;
  live[tree.nodeCount - 1] = true;
  for (int n = tree.nodeCount - 1; n >= 0; --n) {
    if (!live[n]) continue;
    if (first[n] >= 0 && side[n] != Side::Second && side[n] != Side::NegatedSecond)
      live[first[n]] = true;
    if (second[n] >= 0 && side[n] != Side::First) live[second[n]] = true;
  }
  TreeView<T> r = tree;
  r.nodes = nodes;
  r.leaves = leaves;
  r.nodeCount = 0;
  for (int n = 0; n < tree.nodeCount; ++n) {
    if (!live[n]) continue;
    if (side[n] == Side::Both) {
      nodes[r.nodeCount++] = tree.nodes[n];
    } else if (side[n] == Side::NegatedSecond) {
      TreeNode<T> negate;
      negate.op.op = NodeOp::Negate;
      nodes[r.nodeCount++] = negate;
    }
  }
  return r;
}

}  // namespace fm
