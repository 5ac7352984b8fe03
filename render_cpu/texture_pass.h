#pragma once
// The texture pass: the pixels of textured objects (SceneData::textured) get their (u, v) from
// the object's advected samples (core/texture_lookup.h) and their colour from the object's
// texture, and are shaded with that colour in place of the material's, as the CPU renderer's
// tiles render them or after a device rendered the geometry. Runs on the CPU whatever rendered
// the geometry; every pixel is independent, so the result does not depend on the thread count.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/scene.h"
#include "render_cpu/frame.h"

namespace fm {

// What the geometry left at one pixel of a textured object, as FrameBuffers would hold it: all
// the texture pass needs of the pixel. RenderFrame hands these to the pass while it renders, so
// that a textured frame needs no full-frame depth, normal or object buffer.
struct TexturedHit {
  std::uint32_t pixel = 0;  // j · width + i
  int object = -1;          // index in SceneData::objects
  float depth = 0.0f;
  float normal[3] = {0.0f, 0.0f, 0.0f};
};

// Whether the texture pass colours the pixel of a hit: a finite depth and a normal of finite,
// non-zero length. RenderFrame leaves the shading of those pixels to the pass.
inline bool Colourable(const TexturedHit& hit) {
  const double depth = hit.depth, x = hit.normal[0], y = hit.normal[1], z = hit.normal[2];
  const double length2 = x * x + y * y + z * z;
  return std::isfinite(depth) && length2 > 0.0 && std::isfinite(length2);
}

// Per object of the scene: whether SceneData::textured colours it; empty when nothing is textured.
// Entries naming no object of the scene are left for the pass to refuse.
std::vector<char> TexturedObjects(const SceneData& scene);

// `scene` is the scene at the frame's size (SizedScene). `frame` must hold depth, normal and
// object ids; the RGBA of textured pixels (Colourable ones) is replaced (alpha 1) and, when `uv`,
// the uv buffer filled (2 per pixel: u wrapped into [0, period), v; 0 where no textured object
// was hit). A pixel's coordinates are UvLookup::AtPixel's, on a lookup built for the pixels
// the object's hits cover; where that settles nothing, UvLookup::At's, on a lookup built for
// those hits' points. A textured pixel is shaded with the object's material, its colour
// replaced by the texture's linear RGB; by the material's own where the samples give no
// coordinates. Image
// textures are read once per process through OpenImageIO's TextureSystem (again when the file
// changes), decoded to linear RGB (from sRGB where the file says so, or says nothing and stores
// integers) and MIP-mapped, then filtered trilinearly (MipTexture) with the pixel's footprint on
// the surface (ray differentials); u wraps; v clamps on an angular chart whose v stays in [0, 1]
// (a sphere's, ending at the poles) and wraps otherwise. Nothing is done, and
// nothing needed, when the scene has no textured object. Throws IoError naming the file when an
// image cannot be read, ValueError when `frame` lacks a buffer it needs or a textured entry names
// no object; both are checked before any pixel changes. `threads` as RenderSettings::threads.
void ApplyTextures(const SceneData& scene, FrameBuffers& frame, int threads = 0, bool uv = true);

// The hits of the frame's pixels of textured objects, as its depth, normal and object buffers
// hold them, in pixel order (none when nothing is textured). Throws ValueError when a buffer does
// not have the frame's size.
std::vector<TexturedHit> TexturedHitsOf(const SceneData& scene, const FrameBuffers& geometry);

// The same pass on the hits alone, in any order (each pixel at most once): `frame` needs only
// its rgba; its uv buffer is filled as above when `uv`. A hit of an untextured object is left as
// it is. Gives the same bits as ApplyTextures on buffers holding the same values. Throws as
// ApplyTextures does, and ValueError for a hit beyond the frame, before any pixel changes.
void TextureHits(const SceneData& scene, const std::vector<TexturedHit>& hits,
                 FrameBuffers& frame, int threads = 0, bool uv = true);

// The pass as RenderFrame runs it, tile by tile as the tiles render: a tile's textured pixels
// are coloured once its geometry is done, while they are still in the cache. TextureHits is a
// TexturePass and ColourAll.
class TexturePass {
 public:
  // Checks the scene and `frame` (its rgba) as ApplyTextures does and throws as it does, reads
  // the images, builds the textured objects' lookups for the frame's pixels on `threads`
  // threads, and fills `frame`'s uv buffer with 0 when `uv`. Nothing to do when the scene has no
  // textured object. `scene` and `frame` must outlive the pass. Without `buildNow` the lookups
  // are left to BuildLookups, which RenderFrame runs on one of its threads while the others
  // trace; the lookups are the same either way.
  TexturePass(const SceneData& scene, FrameBuffers& frame, int threads, bool uv,
              bool buildNow = true);
  ~TexturePass();
  TexturePass(const TexturePass&) = delete;
  TexturePass& operator=(const TexturePass&) = delete;

  // Whether scene object `object` is textured (false for any index beyond the scene's). Asked
  // at every pixel of a frame, so kept inline.
  bool Textures(int object) const {
    return object >= 0 && std::size_t(object) < targetOf_.size() &&
           targetOf_[std::size_t(object)] >= 0;
  }
  // Builds the lookups the constructor left, on the calling thread; nothing when they are
  // built. Ready afterwards, also when it throws (then WaitReady is false).
  void BuildLookups();
  // Whether the lookups are built (or their build failed), without waiting.
  bool Ready() const;
  // Waits until they are; false when their build failed, and then nothing is to be coloured.
  bool WaitReady() const;
  // Colours the pixel of a hit within the frame (from any thread, each pixel at most once) once
  // the lookups are built; false where its coordinates need the lookup by nearest triangle,
  // which Finish builds.
  bool Colour(const TexturedHit& hit) const;
  // Colours the hits Colour returned false for, in any order (none when the lookups' build
  // failed).
  void Finish(const std::vector<TexturedHit>& left);
  // Colour for every hit, on the pass's threads, then Finish for those it leaves (BuildLookups
  // first, when the constructor left them).
  void ColourAll(const std::vector<TexturedHit>& hits);

 private:
  struct State;
  // Builds the lookups on the pass's threads, or on the calling one alone, then marks them ready
  // (failed, when it throws).
  void Build(bool onThreads);
  std::unique_ptr<State> state_;
  // Per scene object, once the pass is built: its entry in SceneData::textured, or −1.
  std::vector<int> targetOf_;
};

}  // namespace fm
