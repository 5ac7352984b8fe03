#pragma once
// The scene as one image cell's rays see it, and per subcell the objects those rays can meet
// (core/prune.h, METHODS.md "Per-cell pruning"). The decisions are plain FM_CPU_GPU code writing
// into storage the caller provides with a fixed capacity per cell, so the CPU renderer (one cell
// at a time per worker) and a device launcher (every cell at once) take the same decisions and
// render the same pruned views.
#include "prune.h"
#include "scene_view.h"
#include "tile_cull.h"

namespace fm {

// Pruning regions are fixed squares of the image, not the tiles threads take: what a pixel
// evaluates then depends on its position alone, never on the tile size or the backend. Cells
// prune, subcells refine the test of which objects their rays can meet.
inline constexpr int kCellSize = 32;
inline constexpr int kSubcellSize = 8;
inline constexpr int kSubcellsPerCell = (kCellSize / kSubcellSize) * (kCellSize / kSubcellSize);

// What pruning reads beside the scene: every perturbation of the view lies in one array starting
// at `perturbations`, and `supports` (parallel to it) holds the box of each one's {Q >= 0}.
// `leafSupports` has one entry per tree leaf, trees in order: that leaf's first support.
template <class T> struct PruneInput {
  SceneView<T> scene;
  const Perturbation<T>* perturbations;
  const Box<T>* supports;
  const Box<T>* const* leafSupports;
};

template <class T>
FM_CPU_GPU inline const Box<T>* SupportsOf(const PruneInput<T>& in, const FreeFormView<T>& ff) {
  return ff.perturbationCount ? in.supports + (ff.perturbations - in.perturbations) : nullptr;
}

template <class View, class T> struct PrunedObject {
  View view;
  CellSlabs<T> slabs;
  bool present;
};

// The sizes one cell's storage needs: those of the whole scene, since a cell may keep all of it.
struct CellCapacity {
  int perturbations = 0, objects = 0, morphs = 0, trees = 0, treeNodes = 0, treeLeaves = 0;
};

template <class T> inline CellCapacity CapacityOf(const SceneView<T>& v) {
  CellCapacity c;
  c.objects = v.objectCount;
  c.morphs = v.morphCount;
  c.trees = v.treeCount;
  for (int k = 0; k < v.objectCount; ++k) c.perturbations += v.objects[k].perturbationCount;
  for (int k = 0; k < v.morphCount; ++k)
    c.perturbations += v.morphs[k].from.perturbationCount + v.morphs[k].to.perturbationCount;
  for (int k = 0; k < v.treeCount; ++k) {
    c.treeNodes += v.trees[k].nodeCount;
    c.treeLeaves += v.trees[k].leafCount;
    for (int i = 0; i < v.trees[k].leafCount; ++i)
      c.perturbations += v.trees[k].leaves[i].perturbationCount;
  }
  return c;
}

// One cell's pruned scene: arrays of the capacities above.
template <class T> struct CellStore {
  Perturbation<T>* perturbations;
  PrunedObject<FreeFormView<T>, T>* objects;
  PrunedObject<MorphView<T>, T>* morphs;
  PrunedObject<TreeView<T>, T>* trees;
  TreeNode<T>* treeNodes;
  FreeFormView<T>* treeLeaves;
};

// One subcell's selection: arrays of the scene's object, morph and tree counts.
template <class T> struct SubcellStore {
  FreeFormView<T>* objects;
  MorphView<T>* morphs;
  TreeView<T>* trees;
};

template <class T>
FM_CPU_GPU inline FreeFormView<T> PruneCellFreeForm(const PruneInput<T>& in,
                                                    const FreeFormView<T>& ff, PixelRect cell,
                                                    const Box<T>& slab, const CellStore<T>& store,
                                                    int& used) {
  const FreeFormView<T> r = PruneFreeForm(ff, SupportsOf(in, ff), in.scene.camera, cell, slab,
                                          store.perturbations + used);
  used += r.perturbationCount;
  return r;
}

// Prunes every object of the scene over the cell into `store`.
template <class T>
FM_CPU_GPU inline void PruneCell(const PruneInput<T>& in, PixelRect cell,
                                 const CellStore<T>& store) {
  const SceneView<T>& v = in.scene;
  const CameraView<T>& cam = v.camera;
  int used = 0;
  for (int k = 0; k < v.objectCount; ++k) {
    PrunedObject<FreeFormView<T>, T>& o = store.objects[k];
    o.slabs = SlabsOf(cam, v.objects[k].bounds, cell);
    o.present = o.slabs.count > 0;
    if (!o.present) continue;
    o.view = PruneCellFreeForm(in, v.objects[k], cell, o.slabs.whole, store, used);
    o.present = MayMeet(o.view, o.slabs);
  }
  for (int k = 0; k < v.morphCount; ++k) {
    PrunedObject<MorphView<T>, T>& o = store.morphs[k];
    o.slabs = SlabsOf(cam, v.morphs[k].bounds, cell);
    o.present = o.slabs.count > 0;
    if (!o.present) continue;
    o.view = v.morphs[k];
    o.view.from = PruneCellFreeForm(in, o.view.from, cell, o.slabs.whole, store, used);
    o.view.to = PruneCellFreeForm(in, o.view.to, cell, o.slabs.whole, store, used);
    o.present = MayMeet(o.view, o.slabs);
  }
  int nodes = 0, leaves = 0;
  for (int k = 0; k < v.treeCount; ++k) {
    const TreeView<T>& t = v.trees[k];
    PrunedObject<TreeView<T>, T>& o = store.trees[k];
    o.slabs = SlabsOf(cam, t.bounds, cell);
    o.present = o.slabs.count > 0;
    if (o.present) {
      o.view = PruneTree(t, in.leafSupports + leaves, cam, cell, o.slabs.whole,
                         store.treeNodes + nodes, store.treeLeaves + leaves, store.perturbations,
                         used);
      o.present = MayMeet(o.view, o.slabs);
    }
    nodes += t.nodeCount;
    leaves += t.leafCount;
  }
}

template <class T> FM_CPU_GPU inline int PerturbationsOf(const FreeFormView<T>& f) {
  return f.perturbationCount;
}
template <class T> FM_CPU_GPU inline int PerturbationsOf(const MorphView<T>& m) {
  return m.from.perturbationCount + m.to.perturbationCount;
}
template <class T> FM_CPU_GPU inline int PerturbationsOf(const TreeView<T>& t) {
  int n = 0;
  for (int i = 0; i < t.leafCount; ++i) n += t.leaves[i].perturbationCount;
  return n;
}

// Copies to `out`, in scene order, the pruned objects the subcell's rays may meet; returns how
// many, and adds their perturbations to `kept`.
template <class View, class T>
FM_CPU_GPU inline int SelectObjects(const CameraView<T>& cam, const PrunedObject<View, T>* pruned,
                                    int count, PixelRect sub, View* out, int& kept) {
  int selected = 0;
  for (int k = 0; k < count; ++k) {
    const PrunedObject<View, T>& o = pruned[k];
    if (!o.present || !MayMeet(o.view, SlabsOf(cam, o.view.bounds, sub))) continue;
    out[selected++] = o.view;
    kept += PerturbationsOf(o.view);
  }
  return selected;
}

// The cell's scene restricted to the objects the subcell's rays may meet, in scene order; views
// into `cell` and `out`. `kept` receives the perturbations those objects keep.
template <class T>
FM_CPU_GPU inline SceneView<T> SelectSubcell(const PruneInput<T>& in, const CellStore<T>& cell,
                                             PixelRect sub, const SubcellStore<T>& out,
                                             int& kept) {
  SceneView<T> view = in.scene;
  const CameraView<T>& cam = view.camera;
  kept = 0;
  view.objectCount = SelectObjects(cam, cell.objects, in.scene.objectCount, sub, out.objects, kept);
  view.morphCount = SelectObjects(cam, cell.morphs, in.scene.morphCount, sub, out.morphs, kept);
  view.treeCount = SelectObjects(cam, cell.trees, in.scene.treeCount, sub, out.trees, kept);
  view.objects = out.objects;
  view.morphs = out.morphs;
  view.trees = out.trees;
  return view;
}

// The pixels of cell (cx, cy) of a width × height image, and of its subcell s (row major).
FM_CPU_GPU inline PixelRect CellRect(int cx, int cy, int width, int height) {
  const int x0 = cx * kCellSize, y0 = cy * kCellSize;
  return {x0, y0, Min(x0 + kCellSize, width), Min(y0 + kCellSize, height)};
}

FM_CPU_GPU inline PixelRect SubcellRect(PixelRect cell, int s) {
  constexpr int perRow = kCellSize / kSubcellSize;
  const int x0 = cell.x0 + (s % perRow) * kSubcellSize;
  const int y0 = cell.y0 + (s / perRow) * kSubcellSize;
  return {x0, y0, Min(x0 + kSubcellSize, cell.x1), Min(y0 + kSubcellSize, cell.y1)};
}

}  // namespace fm
