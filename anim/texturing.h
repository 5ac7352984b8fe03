#pragma once
// Textured objects of a clip (docs/SCENE_FORMAT.md, "Textures"): the texture description turned
// into advection input frame by frame, and the samples carried from the clip's first frame to any
// later one. Frames advance in order only; a render of any frames replays the advection from the
// first frame, so a chunked or resumed render gives the same frames as a whole one.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "anim/advection.h"
#include "anim/scene_desc.h"
#include "anim/suggest.h"
#include "core/scene.h"

namespace fm {

class Clip;

// The vector fields of the format by the name of their `type`, with the parameters each takes.
struct FieldInfo {
  std::string_view name;  // "twist"
  FieldKind kind;
  Names params;  // besides `type` and `weight`
};
const std::vector<FieldInfo>& Fields();
const FieldInfo& FieldInfoOf(FieldKind kind);

// The affine map from a shape's canonical frame into its enclosing one: a unit sphere to a sphere
// or an ellipsoid, the unit cylinder about z to a cylinder, the z axis to a cone's, paraboloid's
// or hyperboloid's axis, z to a plane's normal; the identity for a bare quadric. The shape's own
// transform is applied last.
Affine ShapePlacement(const ShapeDesc& shape);

// The object's free form in its own frame (its transform left out), the placement of its base and
// each perturbation, and its texture's fields: one frame of advection input. `object` has a
// texture and a valid free form.
AdvectionFrame AdvectionFrameOf(const ObjectDesc& object);

// The chart the texture's description chooses, in the object's frame. The base chart needs a
// sphere, ellipsoid or cylinder base (the loader checks).
ChartSpec ChartSpecOf(const ObjectDesc& object);

// The sample spacing: the texture's, or 1/40 of the longest side of the object's local box.
double SpacingOf(const ObjectDesc& object, const Box<double>& localBounds);

// The most grid cells a texture's spacing may seed over the object's box.
inline constexpr long long kMaxTextureCells = 1LL << 22;

// `path` as written in `file`: relative to the file's folder unless absolute.
std::string ResolveBeside(const std::string& file, const std::string& path);

// Whether OpenImageIO can open the image at `path`; `why` says what failed when not. Always
// false in a build without image and video I/O (FM_ENABLE_IO=OFF; image_probe_none.cpp).
bool ImageReadable(const std::string& path, std::string& why);

// Whether this build reads images at all: false with FM_ENABLE_IO=OFF.
bool BuildReadsImages();

// The advected samples of every textured visible free form of a clip.
class ClipTextures {
 public:
  // Seeds every textured object at the clip's first frame. `threads` as AdvectionSettings.
  explicit ClipTextures(const Clip& clip, int threads = 0);
  ~ClipTextures();
  ClipTextures(ClipTextures&&) noexcept;
  ClipTextures& operator=(ClipTextures&&) noexcept;

  bool Empty() const { return objects_.empty(); }
  int Frame() const { return frame_; }

  // Advances every object's samples frame by frame to `frame` (at or before the current frame:
  // nothing to do when equal; an earlier frame throws ValueError, frames are computed in order).
  // A frame before the clip's first holds the seeded samples.
  void AdvanceTo(int frame);

  // Adds SceneData::textured entries for the current frame to `scene`, which BuildScene made from
  // `desc`, the clip's description at that frame.
  void Attach(const SceneDesc& desc, SceneData& scene) const;

  // Samples of textured object k (in file order of the textured objects).
  const SampleSet& Samples(std::size_t k) const;

 private:
  struct Object;
  const Clip* clip_;
  std::vector<std::unique_ptr<Object>> objects_;
  int frame_ = 0;
};

// The clip's scene at integer `frame` with its textures attached: textures advanced to `frame`
// first. What every render of a clip frame uses.
SceneData TexturedSceneAt(const Clip& clip, ClipTextures& textures, int frame);

}  // namespace fm
