#pragma once
// Texture advection (MATH.md §7, the project's reconstruction of the seed's method): sample points
// with fixed texture coordinates, seeded from a mesh of the surface at the first frame and moved
// frame by frame by vector fields, then returned to F = 0. Everything here is in the object's
// local frame (before its own transform), so a rigid motion of the object moves the samples
// exactly and is never integrated. Frames advance one at a time, in order; the same sequence of
// surfaces gives the same samples bit for bit whatever the thread count.
#include <array>
#include <cstdint>
#include <vector>

#include "core/affine.h"
#include "core/box.h"
#include "core/free_form.h"
#include "core/texture.h"

namespace fm {

enum class FieldKind {
  Stick,    // follow the motion of the base and of each perturbation, weighted by contribution
  Twist,    // rotation about an axis, its angle growing along the axis
  Elastic,  // damped spring toward rest positions that themselves stick
  Jitter    // smooth, temporally coherent tangential noise
};

// One vector field with its parameters at one frame (tracks animate them). Each field's
// displacement over a frame is multiplied by `weight`, and the weighted displacements add.
//
// Stick moves x by Σ_c w_c d_c / Σ_c w_c, where d_c = next.placements[c](previous.placements[c]⁻¹
// (x)) − x is how quadric c carries x, and the weights are each term's share of the previous
// frame's F at x: w_0 = |F_base(x)| for the base, w_i = |f_i| · max(Q_i(x), 0)^k for perturbation
// i. Where every weight is 0 (no perturbation active: on the surface F_base is 0 there too) x
// follows the base. On the surface F_base = −Σ f_i Q_i^k, so under one active perturbation the base
// and the perturbation each get half. A placement that does not change between the frames carries
// nothing (d_c = 0 exactly, not the rounding of P P⁻¹), and one that cannot be inverted carries
// nothing either; over a frame where the number of perturbations changes nothing sticks.
struct FieldParams {
  FieldKind kind = FieldKind::Stick;
  double weight = 1.0;
  // Twist: the axis through `center` along `axis` (nonzero); the samples turn about it by
  // `rate` degrees per frame per unit of distance along the axis from `center`.
  Vec3<double> center{0.0};
  Vec3<double> axis{0.0, 0.0, 1.0};
  double rate = 0.0;
  // Elastic: per frame, velocity += stiffness · (rest − x) − damping · velocity; x += velocity.
  // The rest positions stick (they move by the Stick field at weight 1 whatever the fields), and
  // on frames with an Elastic field they are projected onto F = 0 too, so the spring pulls
  // toward a point of the surface. Elastic is the sample's own motion: with Elastic and no Stick
  // a sample lags behind its sticking rest position and springs toward it.
  double stiffness = 0.1;  // in [0, 1] (ValueError outside: the spring would gain energy)
  double damping = 0.2;    // in [0, 1]
  // Jitter: tangential displacement of at most about `amplitude` per frame, from a noise of
  // feature size `scale` (object units) that changes by `speed` per frame; `seed` picks the noise.
  // The noise is flow noise (Perlin and Neyret): 3D simplex noise of x / scale, C3, whose
  // lattice gradients turn with t = frames advanced · speed, each at about one radian per unit
  // of t; one independent component per axis, each within about [−1, 1]. Its part along the
  // previous frame's ∇F at x is removed.
  double amplitude = 0.0;
  double scale = 0.5;
  double speed = 0.05;
  std::uint64_t seed = 0;
};

// The object's free form at one frame, in its local frame, and the placement of each of its
// quadrics (base first, then each perturbation in order): the affine map from the quadric's own
// canonical frame into the local frame. Stick moves a point by how these placements move from one
// frame to the next.
struct AdvectionFrame {
  Quadric<double> base;
  std::vector<Perturbation<double>> perturbations;
  int degree = 3;
  std::vector<Affine> placements;  // 1 + perturbations.size()
  Box<double> bounds;              // local box containing the solid
  std::vector<FieldParams> fields;
};

struct AdvectionSettings {
  double spacing = 0.05;    // seeding grid spacing, local units
  double splitRatio = 2.0;  // an edge longer than splitRatio · spacing is split at its midpoint
  double mergeRatio = 0.3;  // an edge shorter than mergeRatio · spacing is collapsed
  // While seeding, edges shorter than seedMergeRatio · spacing are collapsed: marching tetrahedra
  // leaves edges from a tenth of the spacing up, and the mesh they make has twice the vertices of
  // one whose edges are about the spacing. From mergeRatio up to half of splitRatio, so that a
  // split's halves are never merged again.
  double seedMergeRatio = 0.5;
  // An edge longer than tearRatio · spacing, or whose midpoint does not project back onto the
  // surface near the edge, tears: its triangles leave the mesh, their samples stay.
  double tearRatio = 6.0;
  // A field that tears the surface apart faster than splits can follow (jitter of several
  // spacings per frame over features of about one) would otherwise multiply the samples every
  // frame: once there are maxGrowth times as many as were seeded, long edges tear instead.
  double maxGrowth = 16.0;
  int projectionSteps = 8;  // Newton steps per sample per frame
  int threads = 0;          // 0: one per hardware thread; the result does not depend on it
};

// The samples of one object: positions in the local frame, with fixed texture coordinates.
struct SampleSet {
  std::vector<Vec3<double>> positions;
  std::vector<Vec2<double>> uvs;
  std::vector<int> charts;                    // per sample
  std::vector<Vec3<double>> rest;             // per sample, for Elastic
  std::vector<Vec3<double>> velocity;         // per sample, for Elastic
  std::vector<std::array<int, 3>> triangles;  // intact ones, outward, same chart
  std::vector<Chart> chartList;               // per chart
};

// What the mesh maintenance of one Step did (splits, tears, Delaunay flips, merges, and loose
// samples dropped for crowding).
struct MeshEdits {
  int splits = 0, tears = 0, flips = 0, merges = 0, dropped = 0;
  int Total() const { return splits + tears + flips + merges + dropped; }
};

class Advection {
 public:
  // Seeds at the first frame: polygonizes `first` over its bounds (widened by half a spacing) at
  // settings.spacing, projects the vertices onto F = 0 (to 1e-12 · the bounds' largest extent),
  // splits the mesh into connected pieces and gives each piece its chart (chart index = piece
  // index; the charts differ only when spec.centerOnComponent, but texture coordinates are never
  // averaged between pieces either way), then edits the mesh as Step does until nothing changes,
  // merging below settings.seedMergeRatio · spacing first and then, so that a frame that does not
  // move the surface changes nothing, below mergeRatio · spacing. Coordinates and rest positions
  // are those of the final positions. Throws ValueError for settings out of range or a
  // surface with no vertex at that spacing.
  Advection(const AdvectionFrame& first, const ChartSpec& spec, const AdvectionSettings& settings);

  // Advances one frame, to the surface `next`: moves every sample by next.fields (displacements
  // taken from the previous frame's surface to this one), projects it onto F = 0 to
  // |F| / |∇F| < 1e-10 · the largest extent of next.bounds (a sample already within that does
  // not move at all), then looks after the mesh: splits edges longer than splitRatio · spacing
  // (the new sample at the projected midpoint, its coordinates averaged across the seam,
  // MidpointUv), tears those longer than tearRatio · spacing or whose midpoint does not project
  // near the edge, flips edges that are far from Delaunay (so that a shear leaves no slivers),
  // and merges edges shorter than mergeRatio · spacing. A merge keeps the surviving sample's
  // position and coordinates (the lower index, unless only the other way is valid) and drops
  // the other; the remaining samples keep their order, new ones are appended. Samples left in no
  // triangle that crowd another sample are dropped. Throws ValueError for a malformed frame.
  void Step(const AdvectionFrame& next);

  const SampleSet& Samples() const { return samples_; }
  // Per half-edge of Samples().triangles, its twin (TextureMesh::twins).
  const std::vector<int>& Twins() const { return twins_; }
  int FramesAdvanced() const { return frames_; }
  const MeshEdits& LastEdits() const { return lastEdits_; }  // of the last Step; none before

 private:
  // Working memory of the mesh edits, kept from frame to frame so that a frame allocates nothing
  // new; no meaning outside MaintainMesh.
  struct EditBuffers {
    std::vector<char> dead, dirtyMark, used;
    std::vector<int> dirty, newIndex, newTriangle;
    // The triangles and their twins are compacted into these, then swapped with them.
    std::vector<std::array<int, 3>> spareTriangles;
    std::vector<int> spareTwins;
  };

  void MoveSamples(const AdvectionFrame& next);
  // Splits, tears, flips and merges (below mergeRatio · spacing), each for at most `passes`
  // rounds; true if anything changed.
  bool MaintainMesh(const AdvectionFrame& frame, int passes, double mergeRatio);

  AdvectionFrame previous_;
  AdvectionSettings settings_;
  SampleSet samples_;
  // twins_[3 t + e]: the half-edge opposite edge e (from vertex e to e + 1) of triangle t, or −1
  // on a boundary. Kept through every edit, so a frame whose edges all keep the spacing costs one
  // pass over the triangles.
  std::vector<int> twins_;
  double seedSize_ = 1.0;   // largest extent of the first frame's bounds
  size_t sampleLimit_ = 0;  // maxGrowth times the seeded count (none while seeding)
  bool hasLoose_ = false;   // some sample is in no triangle: check it for crowding each frame
  EditBuffers buffers_;
  MeshEdits lastEdits_;
  int frames_ = 0;
};

// |F(x)| / |∇F(x)| of the frame's free form: the first-order distance to its surface; ∞ where the
// gradient vanishes.
double SurfaceDistance(const AdvectionFrame& frame, Vec3<double> x);

// The texture coordinate half way between two samples of one chart: b's u is moved by whole
// periods next to a's (core/texture.h Unwrap) before averaging, and the result is brought back
// into [0, uPeriod). Coordinates on either side of a seam (0.99 and 0.01) give 0, not 0.5.
Vec2<double> MidpointUv(Vec2<double> a, Vec2<double> b, double uPeriod);

// The samples mapped to world coordinates by the object's transform, as the renderer reads them,
// with the twins of their triangles' half-edges (Advection::Twins; left out when they do not
// match the triangles).
TextureMesh ToTextureMesh(const SampleSet& samples, const std::vector<int>& twins,
                          const Affine& worldFromLocal, double spacing);

}  // namespace fm
