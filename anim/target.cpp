#include "anim/target.h"

#include <algorithm>
#include <charconv>

#include "anim/blend_table.h"
#include "anim/shape_table.h"
#include "anim/suggest.h"
#include "anim/texturing.h"
#include "core/free_form.h"

namespace fm {
namespace {

struct Segment {
  bool isIndex = false;
  std::string name;       // a named segment
  std::size_t index = 0;  // an [index] segment
};

bool NonNegative(double x) { return x >= 0.0; }
bool Positive(double x) { return x > 0.0; }
bool NonZero(double x) { return x != 0.0; }
bool UnitInterval(double x) { return x >= 0.0 && x <= 1.0; }
bool FieldOfView(double x) { return x > 0.0 && x < 180.0; }
bool ConeAngle(double x) { return x > 0.0 && x < 90.0; }

// "[i]", built without `"[" + std::string`, which GCC 12 misreads as an overlapping copy.
std::string Bracket(std::size_t i) {
  std::string s(1, '[');
  s += std::to_string(i);
  s += ']';
  return s;
}

std::string Quoted(std::string_view text) {
  std::string s(1, '\'');
  s += text;
  s += '\'';
  return s;
}

std::string Plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

class Walker {
 public:
  Walker(SceneDesc& scene, std::vector<Segment> segments)
      : scene_(scene), segments_(std::move(segments)) {}

  TargetResult Run() {
    static const Names top = {"image",  "background", "background_alpha", "camera",
                              "lights", "materials",  "objects"};
    const Segment* s = NextName(top, "the scene", {"format", "timeline"});
    if (!s) return Failed();
    if (s->name == "image") return Image();
    if (s->name == "background")
      return Vector(&scene_.background, {NonNegative, "background components must be >= 0"});
    if (s->name == "background_alpha")
      return Number(&scene_.backgroundAlpha, {UnitInterval, "background_alpha must be in [0, 1]"});
    if (s->name == "camera") return Camera();
    if (s->name == "lights") return Light();
    if (s->name == "materials") return NamedMaterial();
    return Object();
  }

 private:
  // ---- Walking the segments

  bool AtEnd() const { return next_ == segments_.size(); }

  // The path up to the segments consumed so far, as written.
  std::string Written(std::size_t count) const {
    std::string s;
    for (std::size_t i = 0; i < count; ++i) {
      if (segments_[i].isIndex)
        s += Bracket(segments_[i].index);
      else
        s += (i == 0 ? "" : ".") + segments_[i].name;
    }
    return s;
  }
  std::string Here() const { return Written(next_); }

  void Canonical(const std::string& piece) { canonical_ += piece; }
  void CanonicalKey(std::string_view key) {
    if (!canonical_.empty()) canonical_ += ".";
    canonical_ += key;
  }

  TargetResult Failed() const { return {std::nullopt, message_}; }
  std::nullptr_t Fail(std::string message) {
    message_ = std::move(message);
    return nullptr;
  }
  // The next segment as written: a name, or [index].
  std::string NextWritten() const {
    const Segment& s = segments_[next_];
    return s.isIndex ? Bracket(s.index) : s.name;
  }
  TargetResult NothingInside(const char* what) const {
    return {std::nullopt, Here() + " is " + what + "; it has no '" + NextWritten() + "'"};
  }

  // The next segment as a key of a map that holds `allowed`; `fixed` are keys that exist but
  // cannot be animated. A key of `elsewhere` (valid in other places) is refused with `context`.
  const Segment* NextName(const Names& allowed, const std::string& what, const Names& fixed,
                          std::string_view context = {}, const Names& elsewhere = {}) {
    const std::string here = Here();
    if (AtEnd())
      return Fail(here + " is not a number: target one of its values, " + JoinNames(allowed));
    const Segment& s = segments_[next_];
    if (s.isIndex)
      return Fail(here + " is a map, not a list: name one of its values (" + JoinNames(allowed) +
                  ")");
    ++next_;
    if (std::find(allowed.begin(), allowed.end(), s.name) != allowed.end()) {
      CanonicalKey(s.name);
      return &s;
    }
    if (std::find(fixed.begin(), fixed.end(), s.name) != fixed.end())
      return Fail(Here() + " cannot be animated: a track animates numbers");
    const std::string near = DidYouMean(s.name, allowed);
    if (!context.empty() &&
        std::find(elsewhere.begin(), elsewhere.end(), s.name) != elsewhere.end())
      return Fail(std::string(context) + near);
    return Fail(what + " has no '" + s.name + "'" +
                (near.empty() ? " (it has " + JoinNames(allowed) + ")" : near));
  }

  // The next segment as an index into a list of `count` things (`noun` in the singular/plural).
  bool NextIndex(std::size_t count, const char* one, const char* many, std::size_t& out) {
    const std::string here = Here();
    if (AtEnd() || !segments_[next_].isIndex) {
      Fail(here + " is a list: address its entries by index, " + here + "[0]");
      return false;
    }
    const Segment& s = segments_[next_++];
    if (s.index >= count) {
      Fail(Here() + " does not exist: the scene has " + Plural(count, one, many));
      return false;
    }
    Canonical(Bracket(s.index));
    out = s.index;
    return true;
  }

  // ---- Leaves

  TargetResult Leaf(ValueKind kind, std::vector<double*> numbers, ValueRule rule) {
    TargetSlot slot;
    slot.kind = kind;
    slot.numbers = std::move(numbers);
    slot.rule = std::move(rule);
    slot.object = object_;
    if (!AtEnd()) {
      const Segment& s = segments_[next_];
      const std::string here = Here();
      const bool list = kind == ValueKind::Vector || kind == ValueKind::Rotation ||
                        kind == ValueKind::Coefficients;
      if (!list) return NothingInside("a number");
      if (!s.isIndex) return NothingInside("a list of numbers");
      ++next_;
      if (s.index >= slot.numbers.size())
        return {std::nullopt, Here() + " does not exist: " + here + " has " +
                                  std::to_string(slot.numbers.size()) + " components, [0] to [" +
                                  std::to_string(slot.numbers.size() - 1) + "]"};
      Canonical(Bracket(s.index));
      slot.numbers = {slot.numbers[s.index]};
      slot.kind = ValueKind::Number;
      slot.rule.nonZeroName.clear();
      slot.rule.uniform = false;
      if (!AtEnd()) return NothingInside("a number");
    }
    slot.canonical = canonical_;
    return {slot, {}};
  }

  TargetResult Number(double* v, ValueRule rule = {}) {
    return Leaf(ValueKind::Number, {v}, std::move(rule));
  }
  TargetResult Vector(Vec3<double>* v, ValueRule rule = {}) {
    return Leaf(ValueKind::Vector, {&v->x, &v->y, &v->z}, std::move(rule));
  }
  TargetResult NonZeroVector(Vec3<double>* v, std::string_view name) {
    ValueRule rule;
    rule.nonZeroName = std::string(name);
    return Leaf(ValueKind::Vector, {&v->x, &v->y, &v->z}, rule);
  }
  TargetResult Rotation(Vec3<double>* v) {
    return Leaf(ValueKind::Rotation, {&v->x, &v->y, &v->z}, {});
  }
  TargetResult Integer(int* v, int lo, int hi, std::string message) {
    if (!AtEnd()) return NothingInside("an integer");
    TargetSlot slot;
    slot.kind = ValueKind::Integer;
    slot.integer = v;
    slot.rule.lo = lo;
    slot.rule.hi = hi;
    slot.rule.message = std::move(message);
    slot.object = object_;
    slot.canonical = canonical_;
    return {slot, {}};
  }

  // ---- The scene's parts

  TargetResult Image() {
    const Segment* s = NextName({"width", "height"}, Here(), {});
    if (!s) return Failed();
    const std::string range = " must be an integer in 1.." + std::to_string(kMaxImageSide);
    if (s->name == "width") return Integer(&scene_.image.width, 1, kMaxImageSide, "width" + range);
    return Integer(&scene_.image.height, 1, kMaxImageSide, "height" + range);
  }

  TargetResult Camera() {
    CameraDesc& c = scene_.camera;
    const bool perspective = c.projection == Projection::Perspective;
    const Names values = perspective ? Names{"position", "look_at", "up", "fov_y"}
                                     : Names{"position", "look_at", "up", "height"};
    const std::string context =
        perspective ? Here() + ".height is for an orthographic camera; this one is perspective"
                    : Here() + ".fov_y is for a perspective camera; this one is orthographic";
    const Segment* s = NextName(values, Here(), {"type"}, context, {"fov_y", "height"});
    if (!s) return Failed();
    if (s->name == "position") return Vector(&c.position);
    if (s->name == "look_at") return Vector(&c.lookAt);
    if (s->name == "up") return NonZeroVector(&c.up, "up");
    if (s->name == "fov_y")
      return Number(&c.fovYDegrees, {FieldOfView, "fov_y must be in (0, 180) degrees"});
    return Number(&c.height, {Positive, "height must be > 0"});
  }

  TargetResult Light() {
    std::size_t i = 0;
    if (!NextIndex(scene_.lights.size(), "light", "lights", i)) return Failed();
    LightDesc& l = scene_.lights[i];
    const bool directional = l.kind == LightKind::Directional;
    const Names values = directional ? Names{"direction", "color", "intensity"}
                                     : Names{"position", "color", "intensity"};
    const std::string context =
        directional ? Here() + ".position is for a point light; this one is directional"
                    : Here() + ".direction is for a directional light; this one is a point light";
    const Segment* s = NextName(values, Here(), {"type"}, context, {"direction", "position"});
    if (!s) return Failed();
    if (s->name == "direction") return NonZeroVector(&l.direction, "direction");
    if (s->name == "position") return Vector(&l.position);
    if (s->name == "color") return Vector(&l.color, {NonNegative, "color components must be >= 0"});
    return Number(&l.intensity, {NonNegative, "intensity must be >= 0"});
  }

  TargetResult NamedMaterial() {
    const std::string here = Here();
    if (AtEnd() || segments_[next_].isIndex) {
      Fail(here + " are addressed by name: materials.<name>");
      return Failed();
    }
    const Segment& s = segments_[next_++];
    Names names;
    for (const NamedMaterialDesc& m : scene_.materials) names.push_back(m.name);
    for (NamedMaterialDesc& m : scene_.materials) {
      if (m.name != s.name) continue;
      CanonicalKey(m.name);
      return Material(m.material);
    }
    if (names.empty())
      Fail("there is no material named '" + s.name + "': the scene has no materials");
    else
      Fail("there is no material named '" + s.name + "'" + DidYouMean(s.name, names));
    return Failed();
  }

  TargetResult Material(MaterialDesc& m) {
    const Segment* s =
        NextName({"color", "ambient", "diffuse", "specular", "shininess"}, Here(), {});
    if (!s) return Failed();
    if (s->name == "color") return Vector(&m.color, {NonNegative, "color components must be >= 0"});
    double* v = s->name == "ambient"    ? &m.ambient
                : s->name == "diffuse"  ? &m.diffuse
                : s->name == "specular" ? &m.specular
                                        : &m.shininess;
    return Number(v, {NonNegative, s->name + " must be >= 0"});
  }

  TargetResult Object() {
    const std::string here = Here();
    if (AtEnd()) {
      Fail(here + " is not a number: target a value of one object, objects.<name> or objects[0]");
      return Failed();
    }
    const Segment& s = segments_[next_++];
    std::size_t index = 0;
    if (s.isIndex) {
      if (s.index >= scene_.objects.size()) {
        Fail(Here() + " does not exist: the scene has " +
             Plural(scene_.objects.size(), "object", "objects"));
        return Failed();
      }
      index = s.index;
    } else {
      Names names;
      for (const ObjectDesc& o : scene_.objects) names.push_back(o.name);
      const auto it = std::find(names.begin(), names.end(), s.name);
      if (it == names.end()) {
        Fail("there is no object named '" + s.name + "'" + DidYouMean(s.name, names));
        return Failed();
      }
      index = std::size_t(it - names.begin());
    }
    Canonical(Bracket(index));
    ObjectDesc& o = scene_.objects[index];
    object_ = &o;
    const std::string objectPath = Here();
    if (o.morph) {
      if (!AtEnd() && !segments_[next_].isIndex && segments_[next_].name != "morph") {
        Fail(objectPath + " is a morph: of its values only morph.s is animated");
        return Failed();
      }
      const Segment* k = NextName({"morph"}, objectPath, {});
      if (!k) return Failed();
      const Segment* m = NextName({"s"}, Here(), {"from", "to"});
      if (!m) return Failed();
      TargetResult r = Number(&o.morph->s, {UnitInterval, "s must be in [0, 1]"});
      if (r.slot) r.slot->clampToUnit = true;
      return r;
    }
    const char* body = o.tree ? "tree" : "freeform";
    std::string context;
    if (!AtEnd() && !segments_[next_].isIndex) {
      const std::string& name = segments_[next_].name;
      context = Here() + (o.tree ? " is a tree, not a " : " is a free form, not a ") +
                (name == "freeform" ? "free form" : name);
    }
    Names keys = {"translate", "rotate", "scale", "bounds", "material", body};
    if (o.texture) keys.push_back("texture");
    const Segment* k = NextName(keys, Here(), {"name", "visible"}, context,
                                o.tree ? Names{"morph", "freeform"} : Names{"morph", "tree"});
    if (!k) return Failed();
    if (k->name == "texture") return Texture(*o.texture);
    if (k->name == "translate" || k->name == "rotate" || k->name == "scale")
      return Transform(o.transform, k->name);
    if (k->name == "bounds") {
      if (!o.bounds) {
        Fail(objectPath +
             " has no bounds in the file to animate (its box follows from its "
             "quadrics at every frame)");
        return Failed();
      }
      const Segment* b = NextName({"min", "max"}, Here(), {});
      if (!b) return Failed();
      return Vector(b->name == "min" ? &o.bounds->lo : &o.bounds->hi);
    }
    if (k->name == "material") {
      if (!o.materialName.empty()) {
        Fail(objectPath + " uses the named material '" + o.materialName + "': target materials." +
             o.materialName + " instead");
        return Failed();
      }
      return Material(o.material);
    }
    if (k->name == "tree") return TreeNode(*o.tree);
    return FreeForm(o.freeform);
  }

  // Of a texture, only its fields' numbers are animated: its chart and samples are seeded once.
  TargetResult Texture(TextureDesc& t) {
    if (!NextName({"fields"}, Here(),
                  {"chart", "axis", "center", "repeat", "image", "checker", "spacing"}))
      return Failed();
    std::size_t i = 0;
    if (!NextIndex(t.fields.size(), "field", "fields", i)) return Failed();
    FieldParams& p = t.fields[i];
    const FieldInfo& info = FieldInfoOf(p.kind);
    Names values = {"weight"};
    for (std::string_view name : info.params)
      if (name != "seed") values.push_back(name);
    const Segment* s = NextName(values, Here() + " (a " + std::string(info.name) + " field)",
                                {"type", "seed"});
    if (!s) return Failed();
    if (s->name == "weight") return Number(&p.weight);
    if (s->name == "axis") return NonZeroVector(&p.axis, "axis");
    if (s->name == "center") return Vector(&p.center);
    if (s->name == "rate") return Number(&p.rate);
    if (s->name == "stiffness") return Number(&p.stiffness, {UnitInterval, "stiffness must be in [0, 1]"});
    if (s->name == "damping") return Number(&p.damping, {UnitInterval, "damping must be in [0, 1]"});
    if (s->name == "amplitude") return Number(&p.amplitude, {NonNegative, "amplitude must be >= 0"});
    if (s->name == "scale") return Number(&p.scale, {Positive, "scale must be > 0"});
    return Number(&p.speed, {NonNegative, "speed must be >= 0"});
  }

  // A node's values are the keys of its map, except that a morph node's from, to and s and a
  // transform node's translate, rotate and scale are addressed without the kind's own key
  // (`tree.s`, not `tree.morph.s`).
  TargetResult TreeNode(TreeNodeDesc& n) {
    const std::string here = Here();
    const std::size_t operands = n.kind == TreeKind::Morph       ? 2
                                 : n.kind == TreeKind::Transform ? 1
                                                                 : 0;
    if (operands != 0 && n.operands.size() != operands) {
      Fail(here + " has " + Plural(n.operands.size(), "operand", "operands") + ", not " +
           std::to_string(operands));
      return Failed();
    }
    switch (n.kind) {
      case TreeKind::FreeForm: {
        const Segment* s = NextName({"freeform"}, here + " (a freeform leaf)", {});
        if (!s) return Failed();
        return FreeForm(n.freeform);
      }
      case TreeKind::Object:
        Fail(here + " is the object leaf '" + n.object + "': animate objects." + n.object +
             " instead");
        return Failed();
      case TreeKind::Union:
      case TreeKind::Intersection:
      case TreeKind::Subtraction: {
        const char* key = n.kind == TreeKind::Union          ? "union"
                          : n.kind == TreeKind::Intersection ? "intersection"
                                                             : "subtraction";
        const char* article = n.kind == TreeKind::Intersection ? "an " : "a ";
        const Segment* s = NextName({key}, here + " (" + article + key + " node)", {});
        if (!s) return Failed();
        return Operand(n);
      }
      case TreeKind::Morph: {
        const std::string context =
            here + " is a morph node: its values are s, from and to, without 'morph'";
        const Segment* s =
            NextName({"s", "from", "to"}, here + " (a morph node)", {}, context, {"morph"});
        if (!s) return Failed();
        if (s->name == "from") return TreeNode(n.operands[0]);
        if (s->name == "to") return TreeNode(n.operands[1]);
        TargetResult r = Number(&n.s, {UnitInterval, "s must be in [0, 1]"});
        if (r.slot) r.slot->clampToUnit = true;
        return r;
      }
      case TreeKind::Transform: {
        const std::string context =
            here + " is a transform node: its values are translate, rotate, scale and of, " +
            "without 'transform'";
        const Segment* s = NextName({"translate", "rotate", "scale", "of"},
                                    here + " (a transform node)", {}, context, {"transform"});
        if (!s) return Failed();
        if (s->name == "of") return TreeNode(n.operands[0]);
        return Transform(n.transform, s->name);
      }
      case TreeKind::Blend: {
        const BlendInfo* info = BlendInfoOf(n.blend);
        if (!info) {
          Fail(here + " names an operator that is not a blend");
          return Failed();
        }
        Names values;
        for (const BlendParamInfo& p : info->params) values.push_back(p.name);
        values.push_back("of");
        const std::string what = here + " (" + std::string(info->withArticle) + ")";
        std::string elsewhereMessage;
        if (!AtEnd() && !segments_[next_].isIndex)
          elsewhereMessage = here + " is " + std::string(info->withArticle) + ": it has no '" +
                             segments_[next_].name + "'";
        const Segment* s = NextName(values, what, {"blend"}, elsewhereMessage, AllBlendParams());
        if (!s) return Failed();
        if (s->name == "of") return Operand(n);
        for (std::size_t i = 0; i < info->params.size(); ++i) {
          const BlendParamInfo& p = info->params[i];
          if (p.name == s->name) return Number(&n.params[i], {p.ok, std::string(p.rule)});
        }
        return Failed();
      }
    }
    return Failed();
  }

  // The next segment as the index of one of the node's operands, then that operand.
  TargetResult Operand(TreeNodeDesc& n) {
    const std::string here = Here();
    if (AtEnd() || !segments_[next_].isIndex) {
      Fail(here + " is a list: address an operand by index, " + here + "[0]");
      return Failed();
    }
    const Segment& s = segments_[next_++];
    if (s.index >= n.operands.size()) {
      Fail(Here() + " does not exist: " + here + " has " +
           Plural(n.operands.size(), "operand", "operands"));
      return Failed();
    }
    Canonical(Bracket(s.index));
    return TreeNode(n.operands[s.index]);
  }

  TargetResult Transform(TransformDesc& t, std::string_view which) {
    if (which == "translate") return Vector(&t.translate);
    if (which == "rotate") return Rotation(&t.rotateDegrees);
    ValueRule rule{NonZero, "scale must be nonzero"};
    rule.uniform = true;
    return Vector(&t.scale, rule);
  }

  TargetResult FreeForm(FreeFormDesc& ff) {
    if (AtEnd()) {
      TargetSlot slot;
      slot.kind = ValueKind::FreeForm;
      slot.freeform = &ff;
      slot.object = object_;
      slot.canonical = canonical_;
      return {slot, {}};
    }
    const Segment* s = NextName({"base", "degree", "perturbations"}, Here(), {});
    if (!s) return Failed();
    if (s->name == "degree")
      return Integer(&ff.degree, 1, kMaxDegree,
                     "degree must be an integer in 1.." + std::to_string(kMaxDegree));
    if (s->name == "base") {
      // A base of coefficients is the list itself as well: base[3] is base.quadric[3].
      if (ff.base.kind == ShapeKind::Quadric && (AtEnd() || segments_[next_].isIndex)) {
        CanonicalKey("quadric");
        return Coefficients(ff.base);
      }
      return Shape(ff.base, false);
    }
    const std::string here = Here();
    if (AtEnd()) {
      Fail(here + " is a list: address a perturbation by index or name, " + here + "[0]");
      return Failed();
    }
    const Segment& p = segments_[next_++];
    std::size_t index = 0;
    if (p.isIndex) {
      if (p.index >= ff.perturbations.size()) {
        Fail(Here() + " does not exist: " + Written(next_ - 2) + " has " +
             Plural(ff.perturbations.size(), "perturbation", "perturbations"));
        return Failed();
      }
      index = p.index;
    } else {
      Names names;
      for (const PerturbationDesc& d : ff.perturbations)
        if (!d.name.empty()) names.push_back(d.name);
      const auto it = std::find_if(ff.perturbations.begin(), ff.perturbations.end(),
                                   [&](const PerturbationDesc& d) { return d.name == p.name; });
      if (it == ff.perturbations.end()) {
        if (names.empty())
          Fail("there is no perturbation named '" + p.name + "': the perturbations of " +
               Written(next_ - 2) + " have no names; address them by index, " + here + "[0]");
        else
          Fail("there is no perturbation named '" + p.name + "' in " + Written(next_ - 2) +
               DidYouMean(p.name, names));
        return Failed();
      }
      index = std::size_t(it - ff.perturbations.begin());
    }
    Canonical(Bracket(index));
    return Shape(ff.perturbations[index].shape, true, &ff.perturbations[index].factor);
  }

  TargetResult Coefficients(ShapeDesc& shape) {
    std::vector<double*> c;
    for (double& v : shape.coefficients) c.push_back(&v);
    return Leaf(ValueKind::Coefficients, std::move(c), {});
  }

  TargetResult Shape(ShapeDesc& shape, bool perturbation, double* factor = nullptr) {
    const ShapeInfo* info = ShapeInfoOf(shape.kind);
    Names values = {"translate", "rotate", "scale"};
    if (perturbation) values.push_back("factor");
    if (info)
      values.insert(values.begin(), info->params.begin(), info->params.end());
    else
      values.insert(values.begin(), "quadric");
    const std::string what =
        Here() + " (" +
        (info ? std::string(info->withArticle) : "a quadric given by coefficients") + ")";
    Names elsewhere = AllShapeParams();
    elsewhere.push_back("quadric");
    std::string context;
    if (!AtEnd() && !segments_[next_].isIndex) {
      const std::string& name = segments_[next_].name;
      if (name == "quadric")
        context = Here() + " is " + std::string(info ? info->withArticle : "") +
                  ", given by its parameters, not by coefficients";
      else
        context = Here() + " is " +
                  (info ? std::string(info->withArticle) : "a quadric given by coefficients") +
                  ": it has no '" + name + "'";
    }
    const Segment* s = NextName(values, what, {"shape", "name"}, context, elsewhere);
    if (!s) return Failed();
    const std::string& n = s->name;
    if (n == "translate" || n == "rotate" || n == "scale") return Transform(shape.transform, n);
    if (n == "factor") return Number(factor);
    if (n == "quadric") return Coefficients(shape);
    if (n == "center") return Vector(&shape.center);
    if (n == "apex") return Vector(&shape.apex);
    if (n == "vertex") return Vector(&shape.vertex);
    if (n == "radii") return Vector(&shape.radii, {Positive, "radii must be > 0"});
    if (n == "normal") return NonZeroVector(&shape.normal, "normal");
    if (n == "axis") return NonZeroVector(&shape.axis, "axis");
    if (n == "radius") return Number(&shape.radius, {Positive, "radius must be > 0"});
    if (n == "offset") return Number(&shape.offset);
    if (n == "angle")
      return Number(&shape.angleDegrees, {ConeAngle, "angle must be in (0, 90) degrees"});
    if (n == "height") return Number(&shape.height, {Positive, "height must be > 0"});
    return Integer(&shape.sheets, 1, 2, "sheets must be 1 or 2");
  }

  SceneDesc& scene_;
  std::vector<Segment> segments_;
  std::size_t next_ = 0;
  std::string canonical_;
  std::string message_;
  ObjectDesc* object_ = nullptr;
};

// name ('.' name | '[' digits ']')*, where a name runs to the next '.' or '['.
bool Split(std::string_view path, std::vector<Segment>& out, std::string& error) {
  std::size_t i = 0;
  bool expectName = true;
  while (i < path.size() || expectName) {
    if (expectName) {
      const std::size_t end = std::min(path.find_first_of(".[]", i), path.size());
      if (end == i) {
        error = path.empty()
                    ? "the target is empty"
                    : Quoted(path) + " has an empty name at character " + std::to_string(i + 1);
        return false;
      }
      out.push_back({false, std::string(path.substr(i, end - i)), 0});
      i = end;
      expectName = false;
      continue;
    }
    if (path[i] == '.') {
      ++i;
      expectName = true;
    } else if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      const std::string_view digits =
          close == std::string_view::npos ? path.substr(i + 1) : path.substr(i + 1, close - i - 1);
      std::size_t index = 0;
      const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (close == std::string_view::npos || digits.empty() || r.ec != std::errc() ||
          r.ptr != digits.data() + digits.size()) {
        error = Quoted(path) + " has a bad index at character " + std::to_string(i + 1) +
                ": write [0], [1], ...";
        return false;
      }
      out.push_back({true, {}, index});
      i = close + 1;
    } else {
      error = Quoted(path) + " has a stray " + Quoted(path.substr(i, 1)) + " at character " +
              std::to_string(i + 1);
      return false;
    }
  }
  return true;
}

}  // namespace

TargetResult ResolveTarget(SceneDesc& scene, std::string_view path) {
  std::vector<Segment> segments;
  std::string error;
  if (!Split(path, segments, error)) return {std::nullopt, error};
  return Walker(scene, std::move(segments)).Run();
}

bool TargetsOverlap(std::string_view a, std::string_view b) {
  if (a.size() > b.size()) std::swap(a, b);
  return b.substr(0, a.size()) == a &&
         (b.size() == a.size() || b[a.size()] == '.' || b[a.size()] == '[');
}

}  // namespace fm
