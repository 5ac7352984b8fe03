#pragma once
// A scene as its file describes it (docs/SCENE_FORMAT.md): plain values in double precision,
// nested as the YAML is, named shapes kept in their named form so that a timeline can address
// any value by its dotted key path. Every field holds the format's documented default.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "anim/advection.h"
#include "core/blend.h"
#include "core/box.h"
#include "core/error.h"
#include "core/fm_base.h"
#include "core/quadric.h"
#include "core/shading.h"
#include "core/texture.h"

namespace fm {

inline constexpr int kSceneFormat = 1;
inline constexpr int kMaxImageSide = 32768;
inline constexpr long long kMaxImagePixels = 134217728;  // 2^27: 2 GiB of RGBA float

// worldFromLocal = translate · rotate · scale; rotation about x, then y, then z (R = Rz Ry Rx).
struct TransformDesc {
  Vec3<double> translate{0.0};
  Vec3<double> rotateDegrees{0.0};  // key `rotate`
  Vec3<double> scale{1.0};          // a single number in the file is a uniform scale
};

enum class ShapeKind { Quadric, Sphere, Ellipsoid, Plane, Cylinder, Cone, Paraboloid, Hyperboloid };

// One quadric: ten coefficients (key `quadric`, or a bare list for a base), or a named shape
// (key `shape`) with its parameters. Each field is read only by the kinds named beside it.
struct ShapeDesc {
  ShapeKind kind = ShapeKind::Quadric;
  std::array<double, kQuadricCoeffs> coefficients{};  // quadric, in the seed's order
  Vec3<double> center{0.0};                           // sphere, ellipsoid, cylinder, hyperboloid
  Vec3<double> apex{0.0};                             // cone
  Vec3<double> vertex{0.0};                           // paraboloid
  Vec3<double> radii{1.0};                            // ellipsoid
  Vec3<double> normal{0.0, 0.0, 1.0};                 // plane
  Vec3<double> axis{0.0, 0.0, 1.0};                   // cylinder, cone, paraboloid, hyperboloid
  double radius = 1.0;                                // sphere, cylinder, paraboloid, hyperboloid
  double offset = 0.0;                                // plane
  double angleDegrees = 45.0;                         // cone, half angle; key `angle`
  double height = 1.0;                                // hyperboloid
  int sheets = 1;                                     // hyperboloid
  TransformDesc transform;  // applied before the enclosing object's transform
  SourceLocation where;
};

struct PerturbationDesc {
  ShapeDesc shape;
  double factor = 0.0;
  SourceLocation where;
  std::string name = {};  // optional (key `name`); unique within its free form when given
};

struct FreeFormDesc {
  ShapeDesc base;
  int degree = 3;
  std::vector<PerturbationDesc> perturbations;
};

struct MaterialDesc {
  Vec3<double> color{0.8};  // linear RGB
  double ambient = 0.1;
  double diffuse = 0.8;
  double specular = 0.4;
  double shininess = 32.0;
  SourceLocation where;
};

struct NamedMaterialDesc {
  std::string name;
  MaterialDesc material;
};

// A function morph (MATH.md §4): the solid of (1 - s) F_from + s F_to, `from` and `to` naming
// two free-form objects of the scene.
struct MorphDesc {
  std::string from;
  std::string to;
  double s = 0.0;  // in [0, 1]
};

// The kinds of node of a density-function tree (MATH.md §5), by the key that names them.
enum class TreeKind {
  FreeForm,      // `freeform`: a leaf written in place
  Object,        // `object`: a leaf, the free form of another object of the scene
  Union,         // `union`: max, folded left over two or more operands
  Intersection,  // `intersection`: min, folded left
  Subtraction,   // `subtraction`: the first operand minus the second
  Morph,         // `morph`: (1 - s) from + s to
  Transform,     // `transform` with `of`: one operand, moved
  Blend          // `blend` with `of`: a named blend, folded left
};

// One node of a tree as the file writes it. Each field is read only by the kinds named beside it.
struct TreeNodeDesc {
  TreeKind kind = TreeKind::FreeForm;
  FreeFormDesc freeform;               // FreeForm, in the frame of the transforms above it
  std::string object;                  // Object: the name of a free-form object
  TransformDesc transform;             // Transform: applied to its operand, inside those above it
  double s = 0.0;                      // Morph, in [0, 1]
  NodeOp blend = NodeOp::SmoothUnion;  // Blend: the operator
  std::array<double, 3> params{};      // Blend: BlendOp::p, defaults filled in
  std::vector<TreeNodeDesc> operands;  // in order; Morph: from, to; Transform: one
  SourceLocation where;
};

// How a texture's charts are chosen (key `chart`).
enum class ChartChoice {
  Base,        // the base quadric's own parameterisation: sphere or ellipsoid longitude and
               // latitude, cylinder angle and height
  Planar,      // projection along `axis`
  Spherical,   // longitude about `axis` and polar angle from it
  Cylindrical  // angle about `axis` and height along it
};

// A texture carried on a free-form object by advected samples (MATH.md §7).
struct TextureDesc {
  ChartChoice chart = ChartChoice::Spherical;
  Vec3<double> axis{0.0, 0.0, 1.0};   // the chart's z axis in the object's frame
  std::optional<Vec3<double>> center;  // the chart's origin; none: each piece's own centroid
  Vec2<double> repeat{1.0};            // texture repeats in u and v (ChartSpec::scale)
  TextureSource source;                // `checker` (the default) or `image`
  std::optional<double> spacing;       // sample spacing; none: 1/40 of the box's longest side
  std::vector<FieldParams> fields{FieldParams{}};  // `fields`; default: stick alone
  SourceLocation where;
};

struct ObjectDesc {
  std::string name;          // "object<N>" when the file gives none, N the index in `objects`
  bool visible = true;       // hidden objects are not drawn; morphs and trees may still use them
  std::string materialName;  // a key of SceneDesc::materials; empty: `material` below is used
  MaterialDesc material;     // the inline material, or the default one
  TransformDesc transform;
  std::optional<Box<double>> bounds;  // world-space box given by the file
  FreeFormDesc freeform;              // unused when `morph` or `tree` is set
  std::optional<MorphDesc> morph;     // set: this object is a function morph, not a free form
  std::optional<TreeNodeDesc> tree;   // set: this object is a tree, not a free form
  std::optional<TextureDesc> texture;  // free forms only
  SourceLocation where;
};

enum class Projection { Perspective, Orthographic };

struct CameraDesc {
  Projection projection = Projection::Perspective;  // key `type`
  Vec3<double> position{0.0, 0.0, 4.0};
  Vec3<double> lookAt{0.0};  // key `look_at`
  Vec3<double> up{0.0, 1.0, 0.0};
  double fovYDegrees = 40.0;  // key `fov_y`, perspective only
  double height = 2.0;        // world units seen vertically, orthographic only
  SourceLocation where;
};

struct LightDesc {
  LightKind kind = LightKind::Directional;  // key `type`
  Vec3<double> direction{-1.0};             // directional: the way the light travels
  Vec3<double> position{0.0};               // point
  Vec3<double> color{1.0};                  // linear RGB
  double intensity = 1.0;
  SourceLocation where;
};

struct ImageDesc {
  int width = 640;
  int height = 480;
};

struct SceneDesc {
  int format = kSceneFormat;
  ImageDesc image;
  Vec3<double> background{0.0};  // linear RGB
  double backgroundAlpha = 0.0;  // key `background_alpha`
  CameraDesc camera;
  std::vector<LightDesc> lights{LightDesc{}};
  std::vector<NamedMaterialDesc> materials;  // in file order
  std::vector<ObjectDesc> objects;

  std::string file;  // the name the loader was given, as its messages spell it

  // Where each value the loader read came from, by dotted key path: `image.width`,
  // `objects[0].freeform.perturbations[1].factor`, `camera.position[2]`. Maps and lists have an
  // entry too. Defaulted values have none.
  std::map<std::string, SourceLocation> locations;

  // The location of `path`, else of its nearest ancestor that the file gave, else the file alone.
  SourceLocation LocationOf(std::string path) const {
    for (;;) {
      if (auto it = locations.find(path); it != locations.end()) return it->second;
      const std::size_t cut = path.find_last_of(".[");
      if (cut == std::string::npos || cut == 0) break;
      path.resize(cut);
    }
    return {file, 0, 0};
  }
};

}  // namespace fm
