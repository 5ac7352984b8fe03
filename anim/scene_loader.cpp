// The only file that includes yaml-cpp: YAML text to validated description structs.
#include "anim/scene_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <string_view>
#include <vector>

#include "anim/blend_table.h"
#include "anim/scene_build.h"
#include "anim/shape_table.h"
#include "anim/suggest.h"
#include "anim/texturing.h"
#include "core/bounds.h"
#include "core/free_form.h"
#include "core/tree.h"

namespace fm {
namespace {

// ---- Words and numbers in messages

char Lower(char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; }

// Scalar text as a message shows it: one line, not too long.
std::string Excerpt(const std::string& s) {
  std::string line = s.substr(0, s.find('\n'));
  if (line.size() > 40 || line.size() < s.size()) line = line.substr(0, 40) + "...";
  return line;
}

std::string Describe(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "an empty value";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  if (n.Tag() == "!") return "the quoted string \"" + Excerpt(n.Scalar()) + "\"";
  if (n.Tag() != "?") return "'" + Excerpt(n.Scalar()) + "' tagged " + n.Tag();
  return "'" + Excerpt(n.Scalar()) + "'";
}

// Shortest text that reads back as the same double.
std::string FormatNumber(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string FormatVec(Vec3<double> v) {
  return "[" + FormatNumber(v.x) + ", " + FormatNumber(v.y) + ", " + FormatNumber(v.z) + "]";
}

// Six significant digits, for computed values that the file never spelt.
std::string FormatVecApprox(Vec3<double> v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.6g, %.6g, %.6g]", v.x, v.y, v.z);
  return buf;
}

enum class NumberStatus { Ok, NotNumber, Hex, Octal, LeadingZero, NotFinite, Overflow, Underflow };

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// The strict grammar -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?; YAML's other spellings of
// numbers (hex, octal, .inf, .nan, a leading +) are refused rather than guessed at.
NumberStatus ParseNumber(std::string_view s, double& out) {
  std::string body;
  for (char c : s.substr(!s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0)) body += Lower(c);
  for (std::string_view special : {".nan", "nan", ".inf", "inf", ".infinity", "infinity"})
    if (body == special) return NumberStatus::NotFinite;
  if (body.starts_with("0x")) return NumberStatus::Hex;
  if (body.starts_with("0o")) return NumberStatus::Octal;

  std::size_t i = 0;
  if (i < s.size() && s[i] == '-') ++i;
  const std::size_t intStart = i;
  if (i < s.size() && s[i] == '0') {
    ++i;
    if (i < s.size() && IsDigit(s[i])) return NumberStatus::LeadingZero;
  } else {
    while (i < s.size() && IsDigit(s[i])) ++i;
  }
  const std::size_t intEnd = i;
  if (intEnd == intStart) return NumberStatus::NotNumber;
  std::size_t leadingFractionZeros = 0;
  if (i < s.size() && s[i] == '.') {
    const std::size_t start = ++i;
    while (i < s.size() && s[i] == '0') ++i;
    leadingFractionZeros = i - start;
    while (i < s.size() && IsDigit(s[i])) ++i;
    if (i == start) return NumberStatus::NotNumber;
  }
  long long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    const std::size_t start = i;
    while (i < s.size() && IsDigit(s[i])) {
      exponent = std::min(exponent * 10 + (s[i] - '0'), 1000000LL);
      ++i;
    }
    if (i == start) return NumberStatus::NotNumber;
    if (negative) exponent = -exponent;
  }
  if (i != s.size()) return NumberStatus::NotNumber;

  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  if (r.ec == std::errc::result_out_of_range) {
    // Decimal magnitude of the leading digit decides which way it left the range.
    const bool zeroInteger = intEnd - intStart == 1 && s[intStart] == '0';
    const long long magnitude =
        (zeroInteger ? -(long long)leadingFractionZeros : (long long)(intEnd - intStart)) +
        exponent;
    return magnitude > 0 ? NumberStatus::Overflow : NumberStatus::Underflow;
  }
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return NumberStatus::NotNumber;
  return NumberStatus::Ok;
}

// ---- The reader

Names Concat(Names a, const Names& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// A value in the file: its node, where it is, and its dotted key path.
struct Field {
  YAML::Node node;
  SourceLocation where;
  std::string path;
};

class Loader;

// One map's entries, first occurrences only, in file order. Reports duplicate keys on
// construction and unknown keys on CheckKeys.
class MapReader {
 public:
  MapReader(Loader& loader, const Field& map);

  const Field* Get(std::string_view key) const {
    for (const Entry& e : entries_)
      if (e.key == key) return &e.value;
    return nullptr;
  }
  // As Get, reporting the key missing when it is absent.
  const Field* Require(std::string_view key, std::string_view note = {});
  // `context` ("for a sphere") is added to the message of a key that `elsewhere` lists: one that
  // is valid somewhere, only not here.
  void CheckKeys(const Names& allowed, std::string_view context = {}, const Names& elsewhere = {});
  // Whether CheckKeys suggested `key` for a misspelt one.
  bool Suggested(std::string_view key) const { return suggested_.contains(key); }

  std::string Path(std::string_view key) const {
    return self_.path.empty() ? std::string(key) : self_.path + "." + std::string(key);
  }
  struct Entry {
    std::string key;
    SourceLocation keyWhere;
    Field value;
  };
  const std::vector<Entry>& Entries() const { return entries_; }

 private:
  Loader& loader_;
  Field self_;
  std::vector<Entry> entries_;
  std::set<std::string, std::less<>> suggested_;
};

class Loader {
 public:
  explicit Loader(std::string file) : file_(std::move(file)) {}

  ClipDesc Load(const std::string& text);

  SourceLocation Where(const YAML::Mark& m) const {
    if (m.line < 0) return {file_, 0, 0};
    return {file_, m.line + 1, m.column + 1};
  }
  void Error(const SourceLocation& at, std::string key, std::string message) {
    diagnostics_.push_back({at, std::move(key), std::move(message)});
  }
  void Error(const Field& f, std::string message) { Error(f.where, f.path, std::move(message)); }
  void Record(const Field& f) { desc_.locations[f.path] = f.where; }

 private:
  using Check = bool (*)(double);

  Field Element(const Field& list, std::size_t i, const YAML::Node& n) const {
    SourceLocation where = n.Mark().line < 0 ? list.where : Where(n.Mark());
    return {n, where, list.path + "[" + std::to_string(i) + "]"};
  }

  bool IsMap(const Field& f, std::string_view expected) {
    Record(f);
    if (f.node.IsMap()) return true;
    Error(f, "expected " + std::string(expected) + ", got " + Describe(f.node));
    return false;
  }
  bool IsList(const Field& f, std::string_view expected) {
    Record(f);
    if (f.node.IsSequence()) return true;
    Error(f, "expected " + std::string(expected) + ", got " + Describe(f.node));
    return false;
  }

  bool Number(const Field& f, double& out, Check ok = nullptr, std::string_view rule = {},
              std::string_view expected = "a number");
  bool Integer(const Field& f, int& out, int lo, int hi, std::string_view rule);
  bool Text(const Field& f, std::string& out, std::string_view expected);
  bool Vector3(const Field& f, Vec3<double>& out, Check ok = nullptr, std::string_view rule = {});
  bool NonZeroVector(const Field& f, Vec3<double>& out, std::string_view name);

  void Root(const Field& root);
  void Image(const Field& f);
  void Camera(const Field& f);
  void Lights(const Field& f);
  void Light(const Field& f, LightDesc& out);
  void Materials(const Field& f);
  void Material(const Field& f, MaterialDesc& out);
  void Objects(const Field& f);
  void Object(const Field& f, std::size_t index, ObjectDesc& out);
  void FreeForm(const Field& f, FreeFormDesc& out);
  void Shape(MapReader& m, ShapeDesc& out, bool perturbation);
  void ShapeParam(const Field& f, std::string_view param, ShapeDesc& out);
  bool Coefficients(const Field& f, std::array<double, kQuadricCoeffs>& out);
  void Transform(MapReader& m, TransformDesc& out);
  void Bounds(const Field& f, std::optional<Box<double>>& out);
  void Texture(const Field& f, TextureDesc& out);
  void TextureSource(const Field& f, fm::TextureSource& out, bool image);
  void TextureFields(const Field& f, std::vector<FieldParams>& out);
  void TextureChecks(const Field& f, const ObjectDesc& object);
  std::optional<Field> textureChart_, textureSpacing_;  // of the texture read last
  bool Bool(const Field& f, bool& out);
  void Morph(const Field& f, std::size_t index, MorphDesc& out);
  void Tree(const Field& f, std::size_t index, TreeNodeDesc& out);
  void TreeNode(const Field& f, std::size_t index, int depth, TreeNodeDesc& out);
  void TreeOperands(const Field& f, std::size_t index, int depth, std::string_view what,
                    bool exactlyTwo, std::vector<TreeNodeDesc>& out);
  void CrossCheck();
  bool LeavesReady(const TreeNodeDesc& n) const;
  void TreeChecks();
  void ObjectProblemAtKey(const TrackKey& key, const std::string& path, const std::string& when,
                          const std::string& who, bool tree, ObjectProblem problem);

  // The timeline (docs/CLIP_FORMAT.md).
  void Timeline(const Field& f);
  bool Rate(const Field& f, FrameRate& out);
  bool Frame(const Field& f, double& out);
  void Range(const Field& f, FrameRange& out);
  bool ExtrapolationValue(const Field& f, Extrapolation& out);
  bool InterpolationValue(const Field& f, Interpolation& out);
  void TrackEntry(const Field& f, Extrapolation timelineDefault);
  bool KeyValue(const Field& f, const TargetSlot& slot, const std::string& target,
                std::vector<double>& out, std::optional<FreeFormDesc>& state);
  bool HandleValue(const Field& f, bool in, const TargetSlot* slot, std::size_t curves,
                   KeyHandle& out, bool& framesRight);
  struct HandleSeen {
    Field field;
    double frames;
  };
  void HandleChecks(const std::vector<std::optional<HandleSeen>>& in,
                    const std::vector<std::optional<HandleSeen>>& out, const Track& track);
  bool ObjectHadErrors(std::string_view target) const;
  void StateChecks(const Field& f, const TargetSlot& slot, const FreeFormDesc& state);
  void KeyFrameChecks();

  std::string file_;
  SceneDesc desc_;
  std::vector<Diagnostic> diagnostics_;
  struct Use {
    std::string name;
    Field field;
  };
  std::vector<Use> materialUses_;
  std::vector<std::optional<Field>> objectNameFields_;  // per object; nullopt: default name
  std::vector<bool> objectErrors_;                      // per object: it gave a diagnostic
  struct MorphUse {
    std::string name;
    Field field;
    std::size_t object;
  };
  std::vector<MorphUse> morphUses_;
  std::vector<MorphUse> leafUses_;      // the `object` leaves of trees, with the tree's index
  std::vector<std::size_t> treesRead_;  // trees whose transform, bounds and nodes read cleanly
  bool treeTooDeep_ = false;            // the tree being read has been reported too deep

  ClipDesc clip_;
  bool rateGood_ = true;  // false: fps was wrong, so seconds cannot become frames
  struct TrackSeen {
    std::string canonical;
    std::string target;
    SourceLocation where;
  };
  std::vector<TrackSeen> tracksSeen_;
  struct TrackBuilt {
    std::string path;                   // timeline.tracks[i]
    std::optional<std::size_t> object;  // the object it animates
    bool camera = false;                // it animates the camera
  };
  std::vector<TrackBuilt> tracksBuilt_;  // beside clip_.tracks
};

MapReader::MapReader(Loader& loader, const Field& map) : loader_(loader), self_(map) {
  for (auto it = map.node.begin(); it != map.node.end(); ++it) {
    // Copies: `it->` yields a temporary proxy, so a reference into it would dangle.
    const YAML::Node k = it->first;
    const YAML::Node v = it->second;
    const SourceLocation keyWhere = k.Mark().line < 0 ? self_.where : loader_.Where(k.Mark());
    if (!k.IsScalar()) {
      loader_.Error(keyWhere, self_.path, "a key must be a name, got " + Describe(k));
      continue;
    }
    const std::string key = k.Scalar();
    if (const auto first = std::find_if(entries_.begin(), entries_.end(),
                                        [&](const Entry& e) { return e.key == key; });
        first != entries_.end()) {
      loader_.Error(keyWhere, Path(key),
                    "duplicate key '" + key + "' (first given at line " +
                        std::to_string(first->keyWhere.line) + ", column " +
                        std::to_string(first->keyWhere.column) + ")");
      continue;
    }
    // An empty value has no text of its own; yaml-cpp places it where the next token starts.
    SourceLocation valueWhere = loader_.Where(v.Mark());
    if (v.IsNull() && (v.Mark().line != k.Mark().line || valueWhere.line == 0))
      valueWhere = keyWhere;
    entries_.push_back({key, keyWhere, {v, valueWhere, Path(key)}});
  }
}

const Field* MapReader::Require(std::string_view key, std::string_view note) {
  if (const Field* f = Get(key)) return f;
  // A misspelling already reported as an unknown key needs no second message.
  if (!suggested_.contains(key))
    loader_.Error(self_.where, Path(key),
                  "missing required key '" + std::string(key) + "'" + std::string(note));
  return nullptr;
}

void MapReader::CheckKeys(const Names& allowed, std::string_view context, const Names& elsewhere) {
  for (const Entry& e : entries_) {
    if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
    std::string message = "unknown key '" + e.key + "'";
    if (!context.empty() && std::find(elsewhere.begin(), elsewhere.end(), e.key) != elsewhere.end())
      message += " " + std::string(context);
    const std::string_view near = Nearest(e.key, allowed);
    if (e.key == "<<") {
      message += " (YAML merge keys are not supported; alias a whole value instead)";
    } else if (!near.empty()) {
      message += " (did you mean '" + std::string(near) + "'?)";
      suggested_.insert(std::string(near));
    }
    loader_.Error(e.keyWhere, e.value.path, message);
  }
}

bool Loader::Number(const Field& f, double& out, Check ok, std::string_view rule,
                    std::string_view expected) {
  Record(f);
  if (!f.node.IsScalar() || f.node.Tag() != "?") {
    Error(f, "expected " + std::string(expected) + ", got " + Describe(f.node));
    return false;
  }
  const std::string& text = f.node.Scalar();
  double value = 0.0;
  switch (ParseNumber(text, value)) {
    case NumberStatus::Ok:
      break;
    case NumberStatus::NotNumber:
      Error(f, "expected " + std::string(expected) + ", got '" + Excerpt(text) + "'");
      return false;
    case NumberStatus::Hex:
      Error(f,
            "'" + Excerpt(text) + "' is not accepted: write numbers in decimal, not hexadecimal");
      return false;
    case NumberStatus::Octal:
      Error(f, "'" + Excerpt(text) + "' is not accepted: write numbers in decimal, not octal");
      return false;
    case NumberStatus::LeadingZero:
      Error(f, "'" + Excerpt(text) + "' is not accepted: a number has no leading zeros");
      return false;
    case NumberStatus::NotFinite:
      Error(f, "'" + Excerpt(text) + "' is not a finite number");
      return false;
    case NumberStatus::Overflow:
      Error(f, "'" + Excerpt(text) + "' is too large: it overflows to infinity");
      return false;
    case NumberStatus::Underflow:
      Error(f, "'" + Excerpt(text) + "' is too small: it underflows to zero");
      return false;
  }
  if (ok && !ok(value)) {
    Error(f, std::string(rule) + ", got " + Excerpt(text));
    return false;
  }
  out = value;
  return true;
}

bool Loader::Integer(const Field& f, int& out, int lo, int hi, std::string_view rule) {
  double v = 0.0;
  if (!Number(f, v, nullptr, {}, "an integer")) return false;
  if (!(std::floor(v) == v && std::fabs(v) <= double(std::numeric_limits<int>::max()))) {
    Error(f, "expected an integer, got '" + Excerpt(f.node.Scalar()) + "'");
    return false;
  }
  if (v < lo || v > hi) {
    Error(f, std::string(rule) + ", got " + Excerpt(f.node.Scalar()));
    return false;
  }
  out = int(v);
  return true;
}

bool Loader::Text(const Field& f, std::string& out, std::string_view expected) {
  Record(f);
  if (!f.node.IsScalar()) {
    Error(f, "expected " + std::string(expected) + ", got " + Describe(f.node));
    return false;
  }
  out = f.node.Scalar();
  return true;
}

bool Loader::Vector3(const Field& f, Vec3<double>& out, Check ok, std::string_view rule) {
  if (!IsList(f, "a list of 3 numbers")) return false;
  if (f.node.size() != 3) {
    Error(f, "expected a list of 3 numbers, got " + std::to_string(f.node.size()));
    return false;
  }
  Vec3<double> v(0.0);
  bool good = true;
  for (std::size_t i = 0; i < 3; ++i) good &= Number(Element(f, i, f.node[i]), v[int(i)], ok, rule);
  if (good) out = v;
  return good;
}

bool Loader::NonZeroVector(const Field& f, Vec3<double>& out, std::string_view name) {
  Vec3<double> v;
  if (!Vector3(f, v)) return false;
  const double length = glm::length(v);
  if (!(length > 0.0 && IsFinite(length))) {
    Error(f, std::string(name) + " must be nonzero, got " + FormatVec(v));
    return false;
  }
  out = v;
  return true;
}

ClipDesc Loader::Load(const std::string& text) {
  desc_.file = file_;
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    Diagnostic d{Where(e.mark), "", "YAML syntax error: " + e.msg};
    throw ConfigError({d});
  }
  const SourceLocation start{file_, 1, 1};
  if (documents.empty() || documents[0].IsNull()) {
    Error(start, "", "the file is empty; a scene needs at least 'format: 1' and 'objects'");
  } else {
    if (documents.size() > 1)
      Error(Where(documents[1].Mark()), "",
            "the file holds " + std::to_string(documents.size()) +
                " YAML documents; a scene file holds one");
    SourceLocation where = Where(documents[0].Mark());
    if (where.line == 0) where = start;
    try {
      Root({documents[0], where, ""});
    } catch (const YAML::Exception& e) {  // not expected once parsed; reported, not lost
      Error(Where(e.mark), "", "YAML error: " + e.msg);
    }
  }
  std::stable_sort(
      diagnostics_.begin(), diagnostics_.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return std::pair(a.where.line, a.where.column) < std::pair(b.where.line, b.where.column);
      });
  if (!diagnostics_.empty()) throw ConfigError(std::move(diagnostics_));
  clip_.scene = std::move(desc_);
  return std::move(clip_);
}

void Loader::Root(const Field& root) {
  if (!root.node.IsMap()) {
    Error(root, "expected a map of scene settings at the top level, got " + Describe(root.node));
    return;
  }
  MapReader m(*this, root);
  m.CheckKeys({"format", "image", "background", "background_alpha", "camera", "lights", "materials",
               "objects", "timeline"});
  if (const Field* f = m.Require("format", " (write 'format: 1' first)")) {
    int format = 0;
    if (Integer(*f, format, std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), "")) {
      if (format != kSceneFormat)
        Error(*f, "unsupported format " + f->node.Scalar() + " (this reader reads format 1)");
      desc_.format = format;
    }
  }
  if (const Field* f = m.Get("image")) Image(*f);
  if (const Field* f = m.Get("background"))
    Vector3(
        *f, desc_.background, [](double v) { return v >= 0.0; },
        "background components must be >= 0");
  if (const Field* f = m.Get("background_alpha"))
    Number(
        *f, desc_.backgroundAlpha, [](double v) { return v >= 0.0 && v <= 1.0; },
        "background_alpha must be in [0, 1]");
  if (const Field* f = m.Get("camera")) Camera(*f);
  if (const Field* f = m.Get("lights")) Lights(*f);
  if (const Field* f = m.Get("materials")) Materials(*f);
  if (const Field* f = m.Require("objects")) Objects(*f);
  CrossCheck();
  TreeChecks();
  if (const Field* f = m.Get("timeline")) Timeline(*f);
  if (diagnostics_.empty()) KeyFrameChecks();
}

void Loader::Image(const Field& f) {
  if (!IsMap(f, "a map with width and height")) return;
  MapReader m(*this, f);
  m.CheckKeys({"width", "height"});
  const std::string rule = "must be an integer in 1.." + std::to_string(kMaxImageSide);
  bool good = true;
  if (const Field* w = m.Get("width"))
    good &= Integer(*w, desc_.image.width, 1, kMaxImageSide, "width " + rule);
  if (const Field* h = m.Get("height"))
    good &= Integer(*h, desc_.image.height, 1, kMaxImageSide, "height " + rule);
  const long long pixels = (long long)desc_.image.width * desc_.image.height;
  if (good && pixels > kMaxImagePixels)
    Error(f, "an image of " + std::to_string(desc_.image.width) + "x" +
                 std::to_string(desc_.image.height) + " = " + std::to_string(pixels) +
                 " pixels exceeds the limit of " + std::to_string(kMaxImagePixels));
}

void Loader::Camera(const Field& f) {
  if (!IsMap(f, "a camera map")) return;
  const std::size_t before = diagnostics_.size();
  CameraDesc& c = desc_.camera;
  c.where = f.where;
  MapReader m(*this, f);
  bool typeKnown = true;
  if (const Field* t = m.Get("type")) {
    std::string type;
    if (Text(*t, type, "a camera type")) {
      const Names types = {"perspective", "orthographic"};
      if (type == "perspective") {
        c.projection = Projection::Perspective;
      } else if (type == "orthographic") {
        c.projection = Projection::Orthographic;
      } else {
        typeKnown = false;
        const std::string near = DidYouMean(type, types);
        Error(*t, "unknown camera type '" + Excerpt(type) + "'" +
                      (near.empty() ? " (expected " + JoinNames(types) + ")" : near));
      }
    } else {
      typeKnown = false;
    }
  }
  const Names common = {"type", "position", "look_at", "up"};
  if (!typeKnown)
    m.CheckKeys(Concat(common, {"fov_y", "height"}));
  else if (c.projection == Projection::Perspective)
    m.CheckKeys(Concat(common, {"fov_y"}), "for a perspective camera", {"height"});
  else
    m.CheckKeys(Concat(common, {"height"}), "for an orthographic camera", {"fov_y"});

  if (const Field* v = m.Get("position")) Vector3(*v, c.position);
  if (const Field* v = m.Get("look_at")) Vector3(*v, c.lookAt);
  if (const Field* v = m.Get("up")) NonZeroVector(*v, c.up, "up");
  if (const Field* v = m.Get("fov_y"); v && (!typeKnown || c.projection == Projection::Perspective))
    Number(
        *v, c.fovYDegrees, [](double x) { return x > 0.0 && x < 180.0; },
        "fov_y must be in (0, 180) degrees");
  if (const Field* v = m.Get("height");
      v && (!typeKnown || c.projection == Projection::Orthographic))
    Number(
        *v, c.height, [](double x) { return x > 0.0; }, "height must be > 0");
  if (diagnostics_.size() != before) return;

  switch (CheckCamera(c)) {
    case CameraProblem::None:
      break;
    case CameraProblem::NoViewDirection: {
      const Field* at = m.Get("look_at") ? m.Get("look_at") : m.Get("position");
      Error(at ? at->where : f.where, m.Path("look_at"),
            "look_at " + FormatVec(c.lookAt) + " and position " + FormatVec(c.position) +
                " give no view direction");
      break;
    }
    case CameraProblem::UpParallel: {
      const Field* at = m.Get("up");
      Error(at ? at->where : f.where, m.Path("up"),
            "up " + FormatVec(c.up) + " is parallel to the view direction " +
                FormatVec(c.lookAt - c.position) + " (look_at - position)");
      break;
    }
  }
}

void Loader::Lights(const Field& f) {
  if (!IsList(f, "a list of lights")) return;
  desc_.lights.clear();
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    LightDesc light;
    Light(Element(f, i, f.node[i]), light);
    desc_.lights.push_back(light);
  }
}

void Loader::Light(const Field& f, LightDesc& out) {
  if (!IsMap(f, "a light map")) return;
  out.where = f.where;
  MapReader m(*this, f);
  const Names types = {"directional", "point"};
  const Field* t = m.Get("type");
  bool typeKnown = false;
  if (std::string type; t && Text(*t, type, "a light type")) {
    typeKnown = true;
    if (type == "directional") {
      out.kind = LightKind::Directional;
    } else if (type == "point") {
      out.kind = LightKind::Point;
    } else {
      typeKnown = false;
      const std::string near = DidYouMean(type, types);
      Error(*t, "unknown light type '" + Excerpt(type) + "'" +
                    (near.empty() ? " (expected " + JoinNames(types) + ")" : near));
    }
  }
  const Names common = {"type", "color", "intensity"};
  if (!typeKnown)
    m.CheckKeys(Concat(common, {"direction", "position"}));
  else if (out.kind == LightKind::Directional)
    m.CheckKeys(Concat(common, {"direction"}), "for a directional light", {"position"});
  else
    m.CheckKeys(Concat(common, {"position"}), "for a point light", {"direction"});
  if (!t) m.Require("type", " (directional or point)");

  if (!typeKnown || out.kind == LightKind::Directional)
    if (const Field* v = m.Get("direction")) NonZeroVector(*v, out.direction, "direction");
  if (typeKnown && out.kind == LightKind::Point) {
    if (const Field* v = m.Require("position")) Vector3(*v, out.position);
  } else if (!typeKnown) {
    if (const Field* v = m.Get("position")) Vector3(*v, out.position);
  }
  if (const Field* v = m.Get("color"))
    Vector3(
        *v, out.color, [](double x) { return x >= 0.0; }, "color components must be >= 0");
  if (const Field* v = m.Get("intensity"))
    Number(
        *v, out.intensity, [](double x) { return x >= 0.0; }, "intensity must be >= 0");
}

void Loader::Materials(const Field& f) {
  if (!IsMap(f, "a map from material names to materials")) return;
  MapReader m(*this, f);
  for (const MapReader::Entry& e : m.Entries()) {
    NamedMaterialDesc named{e.key, {}};
    Material(e.value, named.material);
    desc_.materials.push_back(named);
  }
}

void Loader::Material(const Field& f, MaterialDesc& out) {
  if (!IsMap(f, "a material map")) return;
  out.where = f.where;
  MapReader m(*this, f);
  m.CheckKeys({"color", "ambient", "diffuse", "specular", "shininess"});
  const Check nonNegative = [](double x) { return x >= 0.0; };
  if (const Field* v = m.Get("color"))
    Vector3(*v, out.color, nonNegative, "color components must be >= 0");
  if (const Field* v = m.Get("ambient"))
    Number(*v, out.ambient, nonNegative, "ambient must be >= 0");
  if (const Field* v = m.Get("diffuse"))
    Number(*v, out.diffuse, nonNegative, "diffuse must be >= 0");
  if (const Field* v = m.Get("specular"))
    Number(*v, out.specular, nonNegative, "specular must be >= 0");
  if (const Field* v = m.Get("shininess"))
    Number(*v, out.shininess, nonNegative, "shininess must be >= 0");
}

void Loader::Objects(const Field& f) {
  if (!IsList(f, "a list of objects")) return;
  if (f.node.size() == 0) Error(f, "objects must list at least one object");
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    ObjectDesc object;
    const std::size_t before = diagnostics_.size();
    Object(Element(f, i, f.node[i]), i, object);
    objectErrors_.push_back(diagnostics_.size() != before);
    desc_.objects.push_back(std::move(object));
  }
}

void Loader::Object(const Field& f, std::size_t index, ObjectDesc& out) {
  out.name = "object" + std::to_string(index);
  out.where = f.where;
  objectNameFields_.emplace_back();
  if (!IsMap(f, "an object map")) return;
  MapReader m(*this, f);
  const Field* morph = m.Get("morph");
  const Field* tree = m.Get("tree");
  const Names freeFormKeys = {"material", "translate", "rotate", "scale",
                              "bounds",   "freeform",  "texture"};
  if (const Field* ff = m.Get("freeform"); morph && ff)
    Error(*ff, "give either 'freeform' or 'morph', not both");
  if (morph && tree)
    Error(*tree, "give either 'morph' or 'tree', not both");
  else if (const Field* ff = m.Get("freeform"); ff && tree)
    Error(*tree, "give either 'freeform' or 'tree', not both");
  if (morph)
    m.CheckKeys({"name", "visible", "morph", "freeform", "tree"}, "for a morph object",
                freeFormKeys);
  else
    m.CheckKeys(Concat({"name", "visible", "morph", "tree"}, freeFormKeys));
  if (const Field* v = m.Get("visible")) Bool(*v, out.visible);
  if (const Field* v = m.Get("name")) {
    std::string name;
    if (Text(*v, name, "a name")) {
      if (name.empty()) {
        Error(*v, "name must not be empty");
      } else {
        out.name = name;
        objectNameFields_.back() = *v;
      }
    }
  }
  if (morph) {
    out.morph.emplace();
    Morph(*morph, index, *out.morph);
    return;
  }
  if (const Field* v = m.Get("material")) {
    if (v->node.IsMap()) {
      Material(*v, out.material);
    } else if (std::string name; Text(*v, name, "a material name or a material map")) {
      out.materialName = name;
      materialUses_.push_back({name, *v});
    }
  }
  // The geometric checks below need the transform, the box and the free form, nothing else.
  const std::size_t before = diagnostics_.size();
  Transform(m, out.transform);
  if (const Field* v = m.Get("bounds")) Bounds(*v, out.bounds);
  if (const Field* t = m.Get("texture")) {
    if (tree) {
      Error(*t, "a texture is carried by a free-form object; a tree object has none");
    } else {
      out.texture.emplace();
      Texture(*t, *out.texture);
    }
  }
  if (tree) {
    // Its geometry is checked once every object is read (TreeChecks): a leaf may name an object
    // further down the list.
    out.tree.emplace();
    Tree(*tree, index, *out.tree);
    if (diagnostics_.size() == before) treesRead_.push_back(index);
    return;
  }
  if (const Field* v = m.Require("freeform")) FreeForm(*v, out.freeform);
  if (diagnostics_.size() != before) return;

  const WorldFreeForm w = ObjectInWorld(out);
  switch (w.problem) {
    case ObjectProblem::None:
      break;
    case ObjectProblem::NotFinite:
      Error(f, "its world-space coefficients overflow: translate, rotate or scale is too extreme");
      break;
    case ObjectProblem::Unbounded:
      Error(f.where, m.Path("bounds"),
            "object is unbounded: give bounds (its base, or a perturbation with factor > 0, is "
            "not an ellipsoid, so no box follows from the quadrics)");
      break;
    case ObjectProblem::Empty:
      Error(f.where, m.Path("freeform"),
            "the solid is empty: the base is negative everywhere and no perturbation adds "
            "material (a solid is where the function is >= 0)");
      break;
    case ObjectProblem::OutOfBounds: {
      const std::optional<Box<double>> automatic = AutomaticBounds(w.base, w.perturbations);
      Error(*m.Get("bounds"), "bounds do not overlap the solid, which lies in min " +
                                  FormatVecApprox(automatic->lo) + ", max " +
                                  FormatVecApprox(automatic->hi));
      break;
    }
  }
  if (const Field* t = m.Get("texture"); t && out.texture && diagnostics_.size() == before)
    TextureChecks(*t, out);
}

// ---- Textures (MATH.md §7)

void Loader::Texture(const Field& f, TextureDesc& out) {
  if (!IsMap(f, "a texture map")) return;
  out.where = f.where;
  MapReader m(*this, f);
  m.CheckKeys({"chart", "axis", "center", "repeat", "image", "checker", "spacing", "fields"});
  textureChart_.reset();
  textureSpacing_.reset();
  if (const Field* v = m.Get("chart")) textureChart_ = *v;
  if (const Field* v = m.Get("spacing")) textureSpacing_ = *v;
  if (const Field* v = m.Get("chart")) {
    std::string chart;
    if (Text(*v, chart, "a chart name")) {
      const Names charts = {"base", "planar", "spherical", "cylindrical"};
      if (chart == "base") {
        out.chart = ChartChoice::Base;
      } else if (chart == "planar") {
        out.chart = ChartChoice::Planar;
      } else if (chart == "spherical") {
        out.chart = ChartChoice::Spherical;
      } else if (chart == "cylindrical") {
        out.chart = ChartChoice::Cylindrical;
      } else {
        const std::string near = DidYouMean(chart, charts);
        Error(*v, "unknown chart '" + Excerpt(chart) + "'" +
                      (near.empty() ? " (expected " + JoinNames(charts) + ")" : near));
      }
    }
  }
  if (const Field* v = m.Get("axis")) NonZeroVector(*v, out.axis, "axis");
  if (const Field* v = m.Get("center")) {
    Vec3<double> c;
    if (Vector3(*v, c)) out.center = c;
  }
  if (out.chart == ChartChoice::Base)
    for (const char* key : {"axis", "center"})
      if (const Field* v = m.Get(key))
        Error(*v, std::string("'") + key +
                      "' places a projection chart; the base chart follows the base quadric");
  const Check positive = [](double x) { return x > 0.0; };
  if (const Field* v = m.Get("repeat")) {
    if (v->node.IsSequence()) {
      Record(*v);
      if (v->node.size() != 2) {
        Error(*v, "expected a number or a list of 2 numbers, got a list of " +
                      std::to_string(v->node.size()));
      } else {
        for (std::size_t i = 0; i < 2; ++i)
          Number(Element(*v, i, v->node[i]), out.repeat[int(i)], positive,
                 "repeat must be > 0");
      }
    } else if (double r = 0.0; Number(*v, r, positive, "repeat must be > 0")) {
      out.repeat = Vec2<double>(r);
    }
  }
  const Field* image = m.Get("image");
  const Field* checker = m.Get("checker");
  if (image && checker) Error(*checker, "give either 'image' or 'checker', not both");
  else if (image) TextureSource(*image, out.source, true);
  else if (checker) TextureSource(*checker, out.source, false);
  if (const Field* v = m.Get("spacing")) {
    double h = 0.0;
    if (Number(*v, h, positive, "spacing must be > 0")) out.spacing = h;
  }
  if (const Field* v = m.Get("fields")) TextureFields(*v, out.fields);
}

void Loader::TextureSource(const Field& f, fm::TextureSource& out, bool image) {
  if (image) {
    std::string path;
    if (!Text(f, path, "an image file name")) return;
    if (path.empty()) {
      Error(f, "image must name a file");
      return;
    }
    out.kind = TextureSource::Kind::Image;
    out.path = ResolveBeside(file_, path);
    std::string why;
    if (!ImageReadable(out.path, why))
      Error(f, "cannot read texture image '" + out.path + "': " + why);
    return;
  }
  out.kind = TextureSource::Kind::Checker;
  if (f.node.IsNull()) return;  // `checker:` alone: the defaults
  if (!IsMap(f, "a checker map with checks and colors")) return;
  MapReader m(*this, f);
  m.CheckKeys({"checks", "colors"});
  if (const Field* v = m.Get("checks"))
    Number(*v, out.checks, [](double x) { return x > 0.0; }, "checks must be > 0");
  if (const Field* v = m.Get("colors")) {
    if (!IsList(*v, "a list of 2 colours")) return;
    if (v->node.size() != 2) {
      Error(*v, "expected a list of 2 colours, got " + std::to_string(v->node.size()));
      return;
    }
    const Check nonNegative = [](double x) { return x >= 0.0; };
    Vector3(Element(*v, 0, v->node[0]), out.colorA, nonNegative, "color components must be >= 0");
    Vector3(Element(*v, 1, v->node[1]), out.colorB, nonNegative, "color components must be >= 0");
  }
}

void Loader::TextureFields(const Field& f, std::vector<FieldParams>& out) {
  out.clear();
  if (!IsList(f, "a list of fields")) return;
  Names types;
  for (const FieldInfo& info : Fields()) types.emplace_back(info.name);
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field e = Element(f, i, f.node[i]);
    if (!IsMap(e, "a field map with a type")) continue;
    MapReader m(*this, e);
    const Field* t = m.Require("type", " (" + JoinNames(types) + ")");
    std::string type;
    const FieldInfo* info = nullptr;
    if (t && Text(*t, type, "a field type")) {
      for (const FieldInfo& candidate : Fields())
        if (candidate.name == type) info = &candidate;
      if (!info) {
        const std::string near = DidYouMean(type, types);
        Error(*t, "unknown field type '" + Excerpt(type) + "'" +
                      (near.empty() ? " (expected " + JoinNames(types) + ")" : near));
      }
    }
    Names all = {"type", "weight"};
    for (const FieldInfo& candidate : Fields())
      for (std::string_view p : candidate.params)
        if (std::find(all.begin(), all.end(), p) == all.end()) all.push_back(p);
    FieldParams p;
    if (!info) {
      m.CheckKeys(all);
      out.push_back(p);
      continue;
    }
    p.kind = info->kind;
    m.CheckKeys(Concat({"type", "weight"}, info->params),
                "for a " + std::string(info->name) + " field", all);
    const Check finite = nullptr;
    const Check nonNegative = [](double x) { return x >= 0.0; };
    const Check unit = [](double x) { return x >= 0.0 && x <= 1.0; };
    const Check positive = [](double x) { return x > 0.0; };
    if (const Field* v = m.Get("weight")) Number(*v, p.weight, finite);
    if (const Field* v = m.Get("axis")) NonZeroVector(*v, p.axis, "axis");
    if (const Field* v = m.Get("center")) Vector3(*v, p.center);
    if (const Field* v = m.Get("rate")) Number(*v, p.rate, finite);
    if (const Field* v = m.Get("stiffness"))
      Number(*v, p.stiffness, unit, "stiffness must be in [0, 1]");
    if (const Field* v = m.Get("damping")) Number(*v, p.damping, unit, "damping must be in [0, 1]");
    if (const Field* v = m.Get("amplitude"))
      Number(*v, p.amplitude, nonNegative, "amplitude must be >= 0");
    if (const Field* v = m.Get("scale")) Number(*v, p.scale, positive, "scale must be > 0");
    if (const Field* v = m.Get("speed")) Number(*v, p.speed, nonNegative, "speed must be >= 0");
    if (const Field* v = m.Get("seed")) {
      int seed = 0;
      if (Integer(*v, seed, 0, std::numeric_limits<int>::max(), "seed must be >= 0"))
        p.seed = std::uint64_t(seed);
    }
    out.push_back(p);
  }
}

// Checks that need the whole object: a base chart's base, and a spacing the surface can be seeded
// at.
void Loader::TextureChecks(const Field& f, const ObjectDesc& object) {
  const TextureDesc& t = *object.texture;
  const ShapeKind base = object.freeform.base.kind;
  if (t.chart == ChartChoice::Base && base != ShapeKind::Sphere && base != ShapeKind::Ellipsoid &&
      base != ShapeKind::Cylinder) {
    const ShapeInfo* info = ShapeInfoOf(base);
    Error(textureChart_ ? *textureChart_ : f, "the base chart needs a sphere, ellipsoid or cylinder base, got " +
                               std::string(info ? info->withArticle : "a bare quadric") +
                               " (choose planar, spherical or cylindrical)");
    return;
  }
  AdvectionFrame frame;
  try {
    frame = AdvectionFrameOf(object);
  } catch (const ValueError&) {
    Error(f, "the object's free form has no box in its own frame to seed the texture in: give "
             "bounds");
    return;
  }
  const double h = SpacingOf(object, frame.bounds);
  const Vec3<double> cells = (frame.bounds.hi - frame.bounds.lo) / h;
  if (cells.x * cells.y * cells.z > double(kMaxTextureCells)) {
    Error(textureSpacing_ ? *textureSpacing_ : f, "spacing " + FormatNumber(h) + " seeds a grid of " +
                          FormatNumber(std::ceil(cells.x) * std::ceil(cells.y) * std::ceil(cells.z)) +
                          " cells over the object's box, more than " +
                          std::to_string(kMaxTextureCells) + ": choose a larger spacing");
  }
}

void Loader::FreeForm(const Field& f, FreeFormDesc& out) {
  if (!IsMap(f, "a freeform map with base, degree and perturbations")) return;
  MapReader m(*this, f);
  m.CheckKeys({"base", "degree", "perturbations"});
  if (const Field* b = m.Require("base")) {
    out.base.where = b->where;
    if (b->node.IsSequence()) {
      out.base.kind = ShapeKind::Quadric;
      Coefficients(*b, out.base.coefficients);
    } else if (b->node.IsMap()) {
      Record(*b);
      MapReader bm(*this, *b);
      Shape(bm, out.base, false);
    } else {
      Record(*b);
      Error(*b, "expected a list of 10 coefficients or a shape map, got " + Describe(b->node));
    }
  }
  if (const Field* v = m.Get("degree"))
    Integer(*v, out.degree, 1, kMaxDegree,
            "degree must be an integer in 1.." + std::to_string(kMaxDegree));
  if (const Field* list = m.Get("perturbations")) {
    if (!IsList(*list, "a list of perturbations")) return;
    if (list->node.size() > std::size_t(kMaxPerturbations))
      Error(*list, std::to_string(list->node.size()) + " perturbations exceed the limit of " +
                       std::to_string(kMaxPerturbations));
    std::map<std::string, std::size_t> named;
    for (std::size_t i = 0; i < list->node.size(); ++i) {
      const Field e = Element(*list, i, list->node[i]);
      PerturbationDesc p;
      p.where = e.where;
      p.shape.where = e.where;
      if (IsMap(e, "a perturbation map")) {
        MapReader pm(*this, e);
        Shape(pm, p.shape, true);
        if (const Field* v = pm.Require("factor")) Number(*v, p.factor);
        if (const Field* v = pm.Get("name"); v && Text(*v, p.name, "a name")) {
          if (p.name.empty()) {
            Error(*v, "name must not be empty");
          } else if (const auto [it, inserted] = named.emplace(p.name, i); !inserted) {
            Error(*v, "perturbation name '" + p.name + "' is already used by " + list->path + "[" +
                          std::to_string(it->second) + "]");
            p.name.clear();
          }
        }
      }
      out.perturbations.push_back(p);
    }
  }
}

void Loader::Shape(MapReader& m, ShapeDesc& out, bool perturbation) {
  Names common = {"translate", "rotate", "scale"};
  if (perturbation) {
    common.push_back("factor");
    common.push_back("name");
  } else if (const Field* f = m.Get("factor")) {
    Error(*f, "a base has no factor; factors belong to perturbations");
    common.push_back("factor");  // reported here, not again as unknown
  }
  const Names anyShape = Concat(Concat(common, {"quadric", "shape"}), AllShapeParams());
  const Field* quadric = m.Get("quadric");
  const Field* shape = m.Get("shape");
  const ShapeInfo* info = nullptr;
  if (quadric && shape) {
    Error(*shape, "give either 'shape' or 'quadric', not both");
    m.CheckKeys(anyShape);
  } else if (quadric) {
    out.kind = ShapeKind::Quadric;
    Coefficients(*quadric, out.coefficients);
    m.CheckKeys(Concat(common, {"quadric"}), "for a quadric given by coefficients",
                AllShapeParams());
  } else if (shape) {
    std::string name;
    if (Text(*shape, name, "a shape name")) {
      Names names;
      for (const ShapeInfo& s : Shapes()) {
        names.push_back(s.name);
        if (s.name == name) info = &s;
      }
      if (!info) {
        const std::string near = DidYouMean(name, names);
        Error(*shape, "unknown shape '" + Excerpt(name) + "'" +
                          (near.empty() ? " (expected " + JoinNames(names) + ")" : near));
      }
    }
    if (info)
      m.CheckKeys(Concat(Concat(common, {"shape"}), info->params),
                  "for " + std::string(info->withArticle), AllShapeParams());
    else
      m.CheckKeys(anyShape);
  } else {
    m.CheckKeys(anyShape);
    m.Require("shape", " (or 'quadric' with 10 coefficients)");
  }
  if (info) {
    out.kind = info->kind;
    for (std::string_view param : info->params) {
      const bool required =
          std::find(info->required.begin(), info->required.end(), param) != info->required.end();
      if (const Field* v = required ? m.Require(param) : m.Get(param)) ShapeParam(*v, param, out);
    }
  }
  Transform(m, out.transform);
}

void Loader::ShapeParam(const Field& f, std::string_view param, ShapeDesc& out) {
  const Check positive = [](double x) { return x > 0.0; };
  if (param == "center") {
    Vector3(f, out.center);
  } else if (param == "apex") {
    Vector3(f, out.apex);
  } else if (param == "vertex") {
    Vector3(f, out.vertex);
  } else if (param == "radii") {
    Vector3(f, out.radii, positive, "radii must be > 0");
  } else if (param == "normal") {
    NonZeroVector(f, out.normal, "normal");
  } else if (param == "axis") {
    NonZeroVector(f, out.axis, "axis");
  } else if (param == "radius") {
    Number(f, out.radius, positive, "radius must be > 0");
  } else if (param == "offset") {
    Number(f, out.offset);
  } else if (param == "angle") {
    Number(
        f, out.angleDegrees, [](double x) { return x > 0.0 && x < 90.0; },
        "angle must be in (0, 90) degrees");
  } else if (param == "height") {
    Number(f, out.height, positive, "height must be > 0");
  } else if (param == "sheets") {
    Integer(f, out.sheets, 1, 2, "sheets must be 1 or 2");
  }
}

bool Loader::Coefficients(const Field& f, std::array<double, kQuadricCoeffs>& out) {
  if (!IsList(f, "a list of 10 coefficients")) return false;
  if (f.node.size() != std::size_t(kQuadricCoeffs)) {
    Error(f, "expected a list of 10 coefficients (qxx qyy qzz qxy qxz qyz qx qy qz q0), got " +
                 std::to_string(f.node.size()));
    return false;
  }
  bool good = true;
  for (std::size_t i = 0; i < out.size(); ++i) good &= Number(Element(f, i, f.node[i]), out[i]);
  return good;
}

void Loader::Transform(MapReader& m, TransformDesc& out) {
  if (const Field* v = m.Get("translate")) Vector3(*v, out.translate);
  if (const Field* v = m.Get("rotate")) Vector3(*v, out.rotateDegrees);
  if (const Field* v = m.Get("scale")) {
    const Check nonZero = [](double x) { return x != 0.0; };
    if (v->node.IsSequence()) {
      Vector3(*v, out.scale, nonZero, "scale must be nonzero");
    } else if (v->node.IsScalar()) {
      double s = 1.0;
      if (Number(*v, s, nonZero, "scale must be nonzero")) out.scale = Vec3<double>(s);
    } else {
      Record(*v);
      Error(*v, "expected a number or a list of 3 numbers, got " + Describe(v->node));
    }
  }
}

void Loader::Bounds(const Field& f, std::optional<Box<double>>& out) {
  if (!IsMap(f, "a map with min and max")) return;
  MapReader m(*this, f);
  m.CheckKeys({"min", "max"});
  Box<double> box;
  const Field* lo = m.Require("min");
  const Field* hi = m.Require("max");
  const bool loGood = lo && Vector3(*lo, box.lo);
  const bool hiGood = hi && Vector3(*hi, box.hi);
  if (!loGood || !hiGood) return;
  if (!(box.lo.x < box.hi.x && box.lo.y < box.hi.y && box.lo.z < box.hi.z)) {
    Error(f, "bounds min " + FormatVec(box.lo) + " must be below max " + FormatVec(box.hi) +
                 " on every axis");
    return;
  }
  out = box;
}

void Loader::CrossCheck() {
  Names defined;
  for (const NamedMaterialDesc& m : desc_.materials) defined.push_back(m.name);
  for (const Use& use : materialUses_) {
    if (std::find(defined.begin(), defined.end(), use.name) != defined.end()) continue;
    if (defined.empty())
      Error(use.field, "material '" + use.name + "' is not defined: the scene has no 'materials'");
    else
      Error(use.field, "material '" + use.name + "' is not defined in 'materials'" +
                           DidYouMean(use.name, defined));
  }
  std::map<std::string, std::size_t> firstByName;
  for (std::size_t i = 0; i < desc_.objects.size(); ++i) {
    const std::string& name = desc_.objects[i].name;
    const auto [it, inserted] = firstByName.emplace(name, i);
    if (inserted) continue;
    const std::optional<Field>& field = objectNameFields_[i];
    const std::string path = "objects[" + std::to_string(i) + "].name";
    const std::string other = "objects[" + std::to_string(it->second) + "]";
    if (field)
      Error(field->where, path, "object name '" + name + "' is already used by " + other);
    else
      Error(desc_.objects[i].where, path,
            "the default name '" + name + "' is already used by " + other + ": give a name");
  }
  Names freeForms;
  for (const ObjectDesc& o : desc_.objects)
    if (!o.morph && !o.tree) freeForms.push_back(o.name);
  for (const MorphUse& use : morphUses_) {
    const auto it = std::find_if(desc_.objects.begin(), desc_.objects.end(),
                                 [&](const ObjectDesc& o) { return o.name == use.name; });
    if (it == desc_.objects.end())
      Error(use.field,
            "there is no object named '" + use.name + "'" + DidYouMean(use.name, freeForms));
    else if (it->morph)
      Error(use.field,
            "'" + use.name + "' is " +
                (std::size_t(it - desc_.objects.begin()) == use.object ? "this morph" : "a morph") +
                "; a morph blends two free forms");
    else if (it->tree)
      Error(use.field, "'" + use.name + "' is a tree; a morph blends two free forms");
  }
  for (const MorphUse& use : leafUses_) {
    const auto it = std::find_if(desc_.objects.begin(), desc_.objects.end(),
                                 [&](const ObjectDesc& o) { return o.name == use.name; });
    const std::string leaf = "; an object leaf names a free-form object";
    if (it == desc_.objects.end())
      Error(use.field,
            "there is no object named '" + use.name + "'" + DidYouMean(use.name, freeForms));
    else if (it->morph)
      Error(use.field, "'" + use.name + "' is a morph" + leaf);
    else if (it->tree)
      Error(use.field,
            "'" + use.name + "' is " +
                (std::size_t(it - desc_.objects.begin()) == use.object ? "this tree" : "a tree") +
                leaf);
    else
      continue;
    objectErrors_[use.object] = true;
  }
}

bool Loader::Bool(const Field& f, bool& out) {
  Record(f);
  if (f.node.IsScalar() && f.node.Tag() == "?" &&
      (f.node.Scalar() == "true" || f.node.Scalar() == "false")) {
    out = f.node.Scalar() == "true";
    return true;
  }
  Error(f, "expected true or false, got " + Describe(f.node));
  return false;
}

void Loader::Morph(const Field& f, std::size_t index, MorphDesc& out) {
  if (!IsMap(f, "a morph map with from, to and s")) return;
  MapReader m(*this, f);
  m.CheckKeys({"from", "to", "s"});
  if (const Field* v = m.Require("from"); v && Text(*v, out.from, "an object name"))
    morphUses_.push_back({out.from, *v, index});
  if (const Field* v = m.Require("to"); v && Text(*v, out.to, "an object name"))
    morphUses_.push_back({out.to, *v, index});
  if (const Field* v = m.Get("s"))
    Number(
        *v, out.s, [](double x) { return x >= 0.0 && x <= 1.0; }, "s must be in [0, 1]");
}

// ---- Trees

const Names kTreeKinds = {"freeform",    "object", "union",     "intersection",
                          "subtraction", "morph",  "transform", "blend"};

// A tree of L leaves has at most 2L - 1 nodes (every operator takes two operands), so the leaf
// limit keeps the node limit too.
static_assert(2 * kMaxTreeLeaves - 1 <= kMaxTreeNodes);

bool UsesObject(const TreeNodeDesc& n, const std::string& name) {
  if (n.kind == TreeKind::Object) return n.object == name;
  return std::any_of(n.operands.begin(), n.operands.end(),
                     [&](const TreeNodeDesc& o) { return UsesObject(o, name); });
}

void Loader::Tree(const Field& f, std::size_t index, TreeNodeDesc& out) {
  treeTooDeep_ = false;
  TreeNode(f, index, 0, out);
  if (treeTooDeep_) return;
  if (const TreeSize size = SizeOfTree(out); size.leaves > kMaxTreeLeaves)
    Error(f, "the tree has " + std::to_string(size.leaves) + " leaves, more than the limit of " +
                 std::to_string(kMaxTreeLeaves));
}

void Loader::TreeNode(const Field& f, std::size_t index, int depth, TreeNodeDesc& out) {
  out.where = f.where;
  if (depth > kMaxTreeStack - 1) {
    // Reported once, at the first node too deep; nothing below it is read.
    if (!treeTooDeep_)
      Error(f, "the tree is nested more than " + std::to_string(kMaxTreeStack - 1) +
                   " levels deep (its evaluation keeps at most " + std::to_string(kMaxTreeStack) +
                   " operands pending)");
    treeTooDeep_ = true;
    return;
  }
  if (!IsMap(f, "a tree node map (" + JoinNames(kTreeKinds) + ")")) return;
  MapReader m(*this, f);
  const Names anyNode =
      Concat(Concat(kTreeKinds, {"of", "translate", "rotate", "scale"}), AllBlendParams());
  std::vector<const MapReader::Entry*> kinds;
  for (const MapReader::Entry& e : m.Entries())
    if (std::find(kTreeKinds.begin(), kTreeKinds.end(), e.key) != kTreeKinds.end())
      kinds.push_back(&e);
  if (kinds.empty()) {
    m.CheckKeys(anyNode);
    // A misspelt kind has been reported as an unknown key with the kind it meant.
    for (std::string_view kind : kTreeKinds)
      if (m.Suggested(kind)) return;
    Error(f, "a tree node needs its kind: one of " + JoinNames(kTreeKinds));
    return;
  }
  if (kinds.size() > 1) {
    for (std::size_t i = 1; i < kinds.size(); ++i)
      Error(kinds[i]->keyWhere, kinds[i]->value.path,
            "give either '" + kinds[0]->key + "' or '" + kinds[i]->key +
                "', not both: a tree node has one kind");
    m.CheckKeys(anyNode);
    return;
  }
  const std::string& kind = kinds[0]->key;
  const Field& v = kinds[0]->value;
  if (kind == "freeform") {
    out.kind = TreeKind::FreeForm;
    m.CheckKeys({"freeform"}, "for a freeform leaf", anyNode);
    FreeForm(v, out.freeform);
  } else if (kind == "object") {
    out.kind = TreeKind::Object;
    m.CheckKeys({"object"}, "for an object leaf", anyNode);
    if (Text(v, out.object, "an object name")) leafUses_.push_back({out.object, v, index});
  } else if (kind == "union" || kind == "intersection" || kind == "subtraction") {
    out.kind = kind == "union"          ? TreeKind::Union
               : kind == "intersection" ? TreeKind::Intersection
                                        : TreeKind::Subtraction;
    const std::string what = kind == "intersection" ? "an intersection" : "a " + kind;
    m.CheckKeys({kind}, "for " + what + " node", anyNode);
    TreeOperands(v, index, depth, what, kind == "subtraction", out.operands);
  } else if (kind == "morph") {
    out.kind = TreeKind::Morph;
    m.CheckKeys({"morph"}, "for a morph node", anyNode);
    if (!IsMap(v, "a morph map with from, to and s")) return;
    MapReader mm(*this, v);
    mm.CheckKeys({"from", "to", "s"});
    out.operands.resize(2);
    if (const Field* from = mm.Require("from")) TreeNode(*from, index, depth + 1, out.operands[0]);
    if (const Field* to = mm.Require("to")) TreeNode(*to, index, depth + 1, out.operands[1]);
    if (const Field* sv = mm.Get("s"))
      Number(
          *sv, out.s, [](double x) { return x >= 0.0 && x <= 1.0; }, "s must be in [0, 1]");
  } else if (kind == "transform") {
    out.kind = TreeKind::Transform;
    m.CheckKeys({"transform", "of"}, "for a transform node", anyNode);
    if (IsMap(v, "a transform map with translate, rotate and scale")) {
      MapReader tm(*this, v);
      tm.CheckKeys({"translate", "rotate", "scale"});
      Transform(tm, out.transform);
    }
    out.operands.resize(1);
    if (const Field* of = m.Require("of", " (the node it moves)"))
      TreeNode(*of, index, depth + 1, out.operands[0]);
  } else {
    out.kind = TreeKind::Blend;
    std::string name;
    const BlendInfo* info = nullptr;
    if (Text(v, name, "a blend name")) {
      info = BlendInfoNamed(name);
      if (!info) {
        const Names names = BlendNames();
        const std::string near = DidYouMean(name, names);
        Error(v, "unknown blend '" + Excerpt(name) + "'" +
                     (near.empty() ? " (expected " + JoinNames(names) + ")" : near));
      }
    }
    if (info) {
      out.blend = info->op;
      Names keys = {"blend", "of"};
      for (const BlendParamInfo& p : info->params) keys.push_back(p.name);
      m.CheckKeys(keys, "for " + std::string(info->withArticle), anyNode);
      for (std::size_t i = 0; i < info->params.size(); ++i) {
        const BlendParamInfo& p = info->params[i];
        out.params[i] = p.byDefault;
        if (const Field* pv = p.required ? m.Require(p.name) : m.Get(p.name))
          Number(*pv, out.params[i], p.ok, p.rule);
      }
    } else {
      m.CheckKeys(Concat({"blend", "of"}, AllBlendParams()));
    }
    if (const Field* of = m.Require("of", " (the list of operands)"))
      TreeOperands(*of, index, depth, "a blend", false, out.operands);
  }
}

void Loader::TreeOperands(const Field& f, std::size_t index, int depth, std::string_view what,
                          bool exactlyTwo, std::vector<TreeNodeDesc>& out) {
  if (!IsList(f, "a list of tree nodes")) return;
  const std::size_t n = f.node.size();
  if (exactlyTwo && n != 2)
    Error(f, std::string(what) + " takes exactly 2 operands (the first minus the second), got " +
                 std::to_string(n));
  else if (!exactlyTwo && n < 2)
    Error(f, std::string(what) + " needs at least 2 operands, got " + std::to_string(n));
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) TreeNode(Element(f, i, f.node[i]), index, depth + 1, out[i]);
}

// Every object leaf below `n` names a free-form object that was read without problems.
bool Loader::LeavesReady(const TreeNodeDesc& n) const {
  if (n.kind == TreeKind::Object) {
    for (std::size_t i = 0; i < desc_.objects.size(); ++i)
      if (desc_.objects[i].name == n.object)
        return !desc_.objects[i].morph && !desc_.objects[i].tree && !objectErrors_[i];
    return false;
  }
  for (const TreeNodeDesc& o : n.operands)
    if (!LeavesReady(o)) return false;
  return true;
}

// The geometric checks of each tree read without problems, as Object makes for a free form.
void Loader::TreeChecks() {
  for (const std::size_t i : treesRead_) {
    const ObjectDesc& o = desc_.objects[i];
    if (!LeavesReady(*o.tree)) continue;
    const std::string path = "objects[" + std::to_string(i) + "]";
    const WorldTree w = TreeInWorld(desc_, o);
    switch (w.problem) {
      case ObjectProblem::None:
        continue;
      case ObjectProblem::NotFinite:
        Error(o.where, path,
              "its world-space coefficients overflow: translate, rotate or scale is too extreme");
        break;
      case ObjectProblem::Unbounded:
        Error(o.where, path + ".bounds",
              "object is unbounded: give bounds (no box follows from its tree's quadrics and "
              "operators)");
        break;
      case ObjectProblem::Empty:
        Error(o.where, path + ".tree",
              "the solid is empty: its tree is >= 0 nowhere (a solid is where the function is "
              ">= 0)");
        break;
      case ObjectProblem::OutOfBounds:
        Error(desc_.LocationOf(path + ".bounds"), path + ".bounds",
              "bounds do not overlap the solid, which lies in min " +
                  FormatVecApprox(w.automatic->lo) + ", max " + FormatVecApprox(w.automatic->hi));
        break;
    }
    objectErrors_[i] = true;
  }
}

// ---- The timeline

// The NTSC rate nearest a decimal one, as a hint.
std::string RatioHint(double fps) {
  for (long long base : {24000LL, 30000LL, 48000LL, 60000LL, 120000LL})
    if (std::fabs(fps - double(base) / 1001.0) < 0.01)
      return " (did you mean " + std::to_string(base) + "/1001?)";
  return {};
}

// A whole number, perhaps negative, in plain digits without leading zeros (spaces around it
// allowed: "30000 / 1001").
bool WholeNumber(std::string_view s, std::int64_t& out) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  bool negative = false;
  if (!s.empty() && s.front() == '-') {
    negative = true;
    s.remove_prefix(1);
  }
  if (s.empty() || (s.size() > 1 && s[0] == '0') || s.size() > 15) return false;
  for (char c : s)
    if (!IsDigit(c)) return false;
  std::from_chars(s.data(), s.data() + s.size(), out);
  if (negative) out = -out;
  return true;
}

bool Loader::Rate(const Field& f, FrameRate& out) {
  Record(f);
  const std::string expected = "fps as a whole number or a ratio such as 30000/1001";
  if (!f.node.IsScalar()) {
    Error(f, "expected " + expected + ", got " + Describe(f.node));
    return false;
  }
  const std::string& text = f.node.Scalar();
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) {
    if (f.node.Tag() != "?") {
      Error(f, "expected " + expected + ", got " + Describe(f.node));
      return false;
    }
    double v = 0.0;
    if (!Number(f, v, nullptr, {}, expected)) return false;
    if (!(v > 0.0)) {
      Error(f, "fps must be > 0, got " + Excerpt(text));
      return false;
    }
    if (std::floor(v) != v || v > 1e9) {
      Error(f, "fps must be a whole number or a ratio of whole numbers, got " + Excerpt(text) +
                   RatioHint(v));
      return false;
    }
    out = {std::int64_t(v), 1};
    return true;
  }
  std::int64_t num = 0, den = 0;
  if (!WholeNumber(std::string_view(text).substr(0, slash), num) ||
      !WholeNumber(std::string_view(text).substr(slash + 1), den)) {
    Error(f, "expected " + expected + ", got '" + Excerpt(text) + "'");
    return false;
  }
  if (den == 0) {
    Error(f, "fps " + Excerpt(text) + " divides by zero");
    return false;
  }
  if (num <= 0 || den < 0) {
    Error(f, "fps must be > 0, got " + Excerpt(text));
    return false;
  }
  const std::int64_t g = std::gcd(num, den);
  out = {num / g, den / g};
  return true;
}

bool Loader::Frame(const Field& f, double& out) {
  const std::string expected = "a frame number or seconds such as \"1.5s\"";
  Record(f);
  if (f.node.IsScalar()) {
    const std::string& text = f.node.Scalar();
    if (text.size() > 1 && text.back() == 's') {
      double seconds = 0.0;
      if (ParseNumber(std::string_view(text).substr(0, text.size() - 1), seconds) ==
          NumberStatus::Ok) {
        if (!rateGood_) return false;  // reported at fps
        const FrameRate r = clip_.rate;
        out = seconds * double(r.num) / double(r.den);
        if (!IsFinite(out)) {
          Error(f, "'" + Excerpt(text) + "' is too large: it overflows to infinity");
          return false;
        }
        return true;
      }
    } else if (f.node.Tag() == "?") {
      return Number(f, out, nullptr, {}, expected);
    }
  }
  Error(f, "expected " + expected + ", got " + Describe(f.node));
  return false;
}

void Loader::Range(const Field& f, FrameRange& out) {
  if (!IsList(f, "a frame range [first, last]")) return;
  if (f.node.size() != 2) {
    Error(f, "expected a frame range [first, last], got " + std::to_string(f.node.size()) +
                 (f.node.size() == 1 ? " frame" : " frames"));
    return;
  }
  double ends[2] = {0.0, 0.0};
  bool good = true;
  for (std::size_t i = 0; i < 2; ++i) {
    const Field e = Element(f, i, f.node[i]);
    if (!Frame(e, ends[i])) {
      good = false;
    } else if (std::floor(ends[i]) != ends[i] || std::fabs(ends[i]) > 1e9) {
      Error(e,
            "a frame range is in whole frames, got " + Excerpt(e.node.Scalar()) +
                (e.node.Scalar() == FormatNumber(ends[i]) ? std::string()
                                                          : " = frame " + FormatNumber(ends[i])));
      good = false;
    }
  }
  if (!good) return;
  if (ends[0] > ends[1]) {
    Error(f, "the frame range [" + FormatNumber(ends[0]) + ", " + FormatNumber(ends[1]) +
                 "] is empty: its first frame is after its last");
    return;
  }
  out = {int(ends[0]), int(ends[1])};
}

bool Loader::ExtrapolationValue(const Field& f, Extrapolation& out) {
  std::string name;
  if (!Text(f, name, "constant or linear")) return false;
  if (name == "constant" || name == "linear") {
    out = name == "constant" ? Extrapolation::Constant : Extrapolation::Linear;
    return true;
  }
  const std::string near = DidYouMean(name, {"constant", "linear"});
  Error(f, "unknown extrapolation '" + Excerpt(name) + "'" +
               (near.empty() ? " (expected constant or linear)" : near));
  return false;
}

bool Loader::InterpolationValue(const Field& f, Interpolation& out) {
  std::string name;
  if (!Text(f, name, "an interpolation name")) return false;
  if (const std::optional<Interpolation> i = InterpolationFromName(name)) {
    out = *i;
    return true;
  }
  Names names(InterpolationNames().begin(), InterpolationNames().end());
  std::string near = DidYouMean(name, names);
  for (const char* family :
       {"sine", "quad", "cubic", "quart", "quint", "expo", "circ", "back", "bounce", "elastic"})
    if (name == family)
      near =
          " (an easing names its side: " + name + "_in, " + name + "_out or " + name + "_in_out)";
  Error(f, "unknown interpolation '" + Excerpt(name) + "'" +
               (near.empty() ? " (expected constant, linear, bezier or an easing such as "
                               "sine_in_out, quad_in or elastic_out)"
                             : near));
  return false;
}

void Loader::Timeline(const Field& f) {
  clip_.hasTimeline = true;
  if (!IsMap(f, "a timeline map with fps, frames and tracks")) return;
  MapReader m(*this, f);
  m.CheckKeys({"fps", "frames", "extrapolate", "tracks"});
  if (const Field* v = m.Get("fps")) rateGood_ = Rate(*v, clip_.rate);
  if (const Field* v = m.Require("frames")) Range(*v, clip_.frames);
  Extrapolation extrapolate = Extrapolation::Constant;
  if (const Field* v = m.Get("extrapolate")) ExtrapolationValue(*v, extrapolate);
  if (const Field* list = m.Get("tracks"); list && IsList(*list, "a list of tracks"))
    for (std::size_t i = 0; i < list->node.size(); ++i)
      TrackEntry(Element(*list, i, list->node[i]), extrapolate);
}

bool Loader::ObjectHadErrors(std::string_view target) const {
  // objects.<name> or objects[<index>]: the object a path starts in.
  if (!target.starts_with("objects") || target.size() < 9) return false;
  std::string_view rest = target.substr(7);
  const bool byIndex = rest[0] == '[';
  if (!byIndex && rest[0] != '.') return false;
  rest.remove_prefix(1);
  const std::string_view id = rest.substr(0, rest.find_first_of(byIndex ? "]" : ".["));
  for (std::size_t i = 0; i < desc_.objects.size(); ++i)
    if (byIndex ? id == std::to_string(i) : id == desc_.objects[i].name) return objectErrors_[i];
  return false;
}

void Loader::StateChecks(const Field& f, const TargetSlot& slot, const FreeFormDesc& state) {
  const ObjectDesc& object = *slot.object;
  if (object.tree) {
    // The state stands in for its leaf while the tree is checked, then the leaf is put back.
    const std::size_t index = std::size_t(slot.object - desc_.objects.data());
    if (objectErrors_[index] || !LeavesReady(*object.tree)) return;
    FreeFormDesc kept = state;
    std::swap(*slot.freeform, kept);
    const ObjectProblem problem = TreeInWorld(desc_, object).problem;
    std::swap(*slot.freeform, kept);
    switch (problem) {
      case ObjectProblem::None:
        break;
      case ObjectProblem::NotFinite:
        Error(f, "in this state the tree's world-space coefficients overflow");
        break;
      case ObjectProblem::Unbounded:
        Error(f,
              "in this state the tree is unbounded: give the object bounds (no box follows "
              "from its tree's quadrics and operators)");
        break;
      case ObjectProblem::Empty:
        Error(f, "in this state the tree's solid is empty: it is >= 0 nowhere");
        break;
      case ObjectProblem::OutOfBounds:
        Error(f, "in this state the object's bounds do not overlap the tree's solid");
        break;
    }
    return;
  }
  ObjectDesc o = object;
  o.freeform = state;
  const WorldFreeForm w = ObjectInWorld(o);
  switch (w.problem) {
    case ObjectProblem::None:
      break;
    case ObjectProblem::NotFinite:
      Error(f, "in this state the object's world-space coefficients overflow");
      break;
    case ObjectProblem::Unbounded:
      Error(f,
            "in this state the object is unbounded: give the object bounds (its base, or a "
            "perturbation with factor > 0, is not an ellipsoid)");
      break;
    case ObjectProblem::Empty:
      Error(f,
            "in this state the solid is empty: the base is negative everywhere and no "
            "perturbation adds material");
      break;
    case ObjectProblem::OutOfBounds:
      Error(f, "in this state the object's bounds do not overlap the solid");
      break;
  }
}

void Loader::ObjectProblemAtKey(const TrackKey& key, const std::string& path,
                                const std::string& when, const std::string& who, bool tree,
                                ObjectProblem problem) {
  switch (problem) {
    case ObjectProblem::None:
      break;
    case ObjectProblem::NotFinite:
      Error(key.where, path, when + who + "has world-space coefficients that overflow");
      break;
    case ObjectProblem::Unbounded:
      Error(key.where, path,
            when + who + "is unbounded: give it bounds " +
                (tree ? "(no box follows from its tree's quadrics and operators)"
                      : "(its base, or a perturbation with factor > 0, is not an ellipsoid, so "
                        "no box follows from the quadrics)"));
      break;
    case ObjectProblem::Empty:
      Error(key.where, path,
            when + "the solid of " + who + "is empty: " +
                (tree ? "its tree is >= 0 nowhere"
                      : "the base is negative everywhere and no perturbation adds material"));
      break;
    case ObjectProblem::OutOfBounds:
      Error(key.where, path, when + "the bounds of " + who + "do not overlap its solid");
      break;
  }
}

// The scene at each key of a track that moves an object or the camera must build: a key can make
// an object unbounded (a coefficient), empty, or leave the camera without a view. Between keys
// nothing is checked (docs/CLIP_FORMAT.md, "Values between keys").
void Loader::KeyFrameChecks() {
  for (std::size_t t = 0; t < clip_.tracks.size(); ++t) {
    const TrackBuilt& built = tracksBuilt_[t];
    if (!built.object && !built.camera) continue;
    for (std::size_t k = 0; k < clip_.tracks[t].keys.size(); ++k) {
      const TrackKey& key = clip_.tracks[t].keys[k];
      SceneDesc at = desc_;
      for (const Track& track : clip_.tracks) track.ApplyTo(at, key.frame);
      const std::string path = built.path + ".keys[" + std::to_string(k) + "]";
      const std::string when = "at this key (frame " + FormatNumber(key.frame) + ") ";
      if (built.camera) {
        switch (CheckCamera(at.camera)) {
          case CameraProblem::None:
            break;
          case CameraProblem::NoViewDirection:
            Error(key.where, path,
                  when + "the camera has no view: look_at " + FormatVecApprox(at.camera.lookAt) +
                      " and position " + FormatVecApprox(at.camera.position) + " coincide");
            break;
          case CameraProblem::UpParallel:
            Error(key.where, path,
                  when + "the camera's up " + FormatVecApprox(at.camera.up) +
                      " is parallel to its view direction");
            break;
        }
        continue;
      }
      const ObjectDesc& o = at.objects[*built.object];
      const std::string who = "'" + o.name + "' ";
      if (o.tree) {
        ObjectProblemAtKey(key, path, when, who, true, TreeInWorld(at, o).problem);
        continue;
      }
      ObjectProblemAtKey(key, path, when, who, false, ObjectInWorld(o).problem);
      // A tree that uses the object as a leaf moves with it.
      for (const ObjectDesc& t : at.objects)
        if (t.tree && UsesObject(*t.tree, o.name))
          ObjectProblemAtKey(key, path, when, "'" + t.name + "' (a tree using '" + o.name + "') ",
                             true, TreeInWorld(at, t).problem);
    }
  }
}

bool Loader::KeyValue(const Field& f, const TargetSlot& slot, const std::string& target,
                      std::vector<double>& out, std::optional<FreeFormDesc>& state) {
  const ValueRule& rule = slot.rule;
  auto shape = [&](bool good, std::string_view expected) {
    if (good) return true;
    Record(f);
    Error(f, "expected " + std::string(expected) + " for " + target + ", got " + Describe(f.node));
    return false;
  };
  switch (slot.kind) {
    case ValueKind::Number: {
      double v = 0.0;
      if (!shape(f.node.IsScalar(), "a number") || !Number(f, v, rule.ok, rule.message))
        return false;
      out = {v};
      return true;
    }
    case ValueKind::Integer: {
      int v = 0;
      if (!shape(f.node.IsScalar(), "an integer") || !Integer(f, v, rule.lo, rule.hi, rule.message))
        return false;
      out = {double(v)};
      return true;
    }
    case ValueKind::Vector:
    case ValueKind::Rotation: {
      Vec3<double> v(0.0);
      if (rule.uniform && f.node.IsScalar()) {
        double x = 0.0;
        if (!Number(f, x, rule.ok, rule.message)) return false;
        v = Vec3<double>(x);
      } else if (!shape(f.node.IsSequence(),
                        rule.uniform ? "a number or a list of 3 numbers" : "a list of 3 numbers")) {
        return false;
      } else if (!rule.nonZeroName.empty() ? !NonZeroVector(f, v, rule.nonZeroName)
                                           : !Vector3(f, v, rule.ok, rule.message)) {
        return false;
      }
      out = {v.x, v.y, v.z};
      return true;
    }
    case ValueKind::Coefficients: {
      std::array<double, kQuadricCoeffs> c{};
      if (!shape(f.node.IsSequence(), "a list of 10 coefficients") || !Coefficients(f, c))
        return false;
      out.assign(c.begin(), c.end());
      return true;
    }
    case ValueKind::FreeForm: {
      if (!shape(f.node.IsMap(), "a freeform map with base, degree and perturbations"))
        return false;
      const std::size_t before = diagnostics_.size();
      FreeFormDesc ff;
      FreeForm(f, ff);
      if (diagnostics_.size() != before) return false;
      StateChecks(f, slot, ff);
      state = std::move(ff);  // matched against the first state even when it failed the checks
      return diagnostics_.size() == before;
    }
  }
  return false;
}

bool Loader::HandleValue(const Field& f, bool in, const TargetSlot* slot, std::size_t curves,
                         KeyHandle& out, bool& framesRight) {
  const std::string expected =
      std::string("a handle [dframe, dvalue]") +
      (in ? " pointing back in time, such as [-4, 0.5]" : ", such as [4, 0.5]");
  if (!IsList(f, expected)) return false;
  if (f.node.size() != 2) {
    Error(f, "expected " + expected + ", got " + std::to_string(f.node.size()) + " numbers");
    return false;
  }
  const Field df = Element(f, 0, f.node[0]);
  const Field dv = Element(f, 1, f.node[1]);
  bool good = Frame(df, out.frames);
  if (good && in && !(out.frames < 0.0)) {
    Error(df, "an in handle points back in time: its dframe must be < 0, got " +
                  Excerpt(df.node.Scalar()));
    good = false;
  } else if (good && !in && !(out.frames > 0.0)) {
    Error(df, "an out handle points forward in time: its dframe must be > 0, got " +
                  Excerpt(df.node.Scalar()));
    good = false;
  }
  framesRight = good;
  if (!slot) return false;
  if (curves == 1) {
    double v = 0.0;
    if (!Number(dv, v, nullptr, {}, "a number (the change of value at the handle)")) return false;
    out.values = {v};
  } else if (dv.node.IsScalar()) {  // one change for every component
    double v = 0.0;
    if (!Number(dv, v)) return false;
    out.values.assign(curves, v);
  } else {
    if (!IsList(dv,
                "a number or a list of " + std::to_string(curves) + " numbers (one per component)"))
      return false;
    if (dv.node.size() != curves) {
      Error(dv, "expected a number or a list of " + std::to_string(curves) +
                    " numbers (one per component), got " + std::to_string(dv.node.size()));
      return false;
    }
    out.values.resize(curves);
    for (std::size_t i = 0; i < curves; ++i)
      good &= Number(Element(dv, i, dv.node[i]), out.values[i]);
  }
  return good;
}

void Loader::HandleChecks(const std::vector<std::optional<HandleSeen>>& in,
                          const std::vector<std::optional<HandleSeen>>& out, const Track& track) {
  // Only time running backwards is refused: a handle beside a segment that is not bezier is kept
  // and has no effect, as in Blender.
  const std::vector<TrackKey>& keys = track.keys;
  const std::size_t n = keys.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (const std::optional<HandleSeen>& h = out[i]; h && i + 1 < n) {
      const double reach = keys[i].frame + h->frames;
      if (reach > keys[i + 1].frame)
        Error(h->field, "the out handle reaches frame " + FormatNumber(reach) +
                            ", past the next key at frame " + FormatNumber(keys[i + 1].frame) +
                            ": time would run backwards");
    }
    if (const std::optional<HandleSeen>& h = in[i]; h && i > 0) {
      const double reach = keys[i].frame + h->frames;
      if (reach < keys[i - 1].frame)
        Error(h->field, "the in handle reaches back to frame " + FormatNumber(reach) +
                            ", past the previous key at frame " + FormatNumber(keys[i - 1].frame) +
                            ": time would run backwards");
    }
  }
}

void Loader::TrackEntry(const Field& f, Extrapolation timelineDefault) {
  if (!IsMap(f, "a track map with target and keys")) return;
  MapReader m(*this, f);
  m.CheckKeys({"target", "interpolation", "extrapolate", "keys"});
  Track track;
  track.where = f.where;
  std::optional<TargetSlot> slot;
  if (const Field* t = m.Require("target"); t && Text(*t, track.target, "a target path")) {
    TargetResult r = ResolveTarget(desc_, track.target);
    if (r.slot) {
      slot = std::move(r.slot);
      track.canonical = slot->canonical;
      bool overlaps = false;
      for (const TrackSeen& seen : tracksSeen_) {
        if (!TargetsOverlap(seen.canonical, track.canonical)) continue;
        overlaps = true;
        Error(*t, "the track at line " + std::to_string(seen.where.line) + ", column " +
                      std::to_string(seen.where.column) + " already animates " +
                      (seen.canonical == track.canonical ? "this value ('" + seen.target + "')"
                       : seen.canonical.size() < track.canonical.size()
                           ? "all of '" + seen.target + "', which holds this value"
                           : "'" + seen.target + "', which is part of this value") +
                      ": a value takes one track");
      }
      // An overlapping track is reported once, not again by the tracks after it.
      if (!overlaps) tracksSeen_.push_back({track.canonical, track.target, t->where});
    } else if (!ObjectHadErrors(track.target)) {
      Error(*t, r.message);
    }
  }
  const bool integer = slot && slot->kind == ValueKind::Integer;
  const bool state = slot && slot->kind == ValueKind::FreeForm;
  Interpolation defaultInterpolation;
  if (integer) defaultInterpolation.mode = InterpolationMode::Constant;
  auto heldOnly = [&](const Field& at, Interpolation i) {
    if (integer && i.mode != InterpolationMode::Constant)
      Error(at, track.target +
                    " is an integer, held from key to key: its interpolation must be "
                    "constant, not " +
                    InterpolationName(i));
  };
  if (const Field* v = m.Get("interpolation"); v && InterpolationValue(*v, defaultInterpolation))
    heldOnly(*v, defaultInterpolation);
  track.extrapolate = timelineDefault;
  if (const Field* v = m.Get("extrapolate"); v && ExtrapolationValue(*v, track.extrapolate)) {
    if (integer && track.extrapolate == Extrapolation::Linear)
      Error(*v, track.target +
                    " is an integer, held beyond its keys: its extrapolation must be "
                    "constant, not linear");
  } else if (integer) {
    track.extrapolate = Extrapolation::Constant;  // the timeline's default: integers are held
  }
  if (slot) {
    track.kind = slot->kind;
    track.clampToUnit = slot->clampToUnit;
    switch (slot->kind) {
      case ValueKind::Number:
        track.channels = {Channel::Number};
        break;
      case ValueKind::Integer:
        track.channels = {Channel::Held};
        break;
      case ValueKind::Rotation:
        track.channels.assign(3, Channel::Rotation);
        break;
      default:
        track.channels.assign(slot->Components(), Channel::Number);
        break;
    }
  }

  const Field* list = m.Require("keys");
  if (!list || !IsList(*list, "a list of keys")) return;
  if (list->node.size() == 0) {
    Error(*list, "a track needs at least one key");
    return;
  }
  bool good = slot.has_value();
  bool framesGood = true;  // every key has a frame, in order: handles can be checked against them
  const std::size_t before = diagnostics_.size();
  std::vector<std::optional<HandleSeen>> inFields, outFields;
  std::optional<double> previous;
  std::optional<SourceLocation> previousWhere;
  for (std::size_t i = 0; i < list->node.size(); ++i) {
    const Field e = Element(*list, i, list->node[i]);
    TrackKey key;
    key.where = e.where;
    key.interpolation = defaultInterpolation;
    inFields.emplace_back();
    outFields.emplace_back();
    if (!IsMap(e, "a key map with frame and value")) {
      good = framesGood = false;
      continue;
    }
    MapReader km(*this, e);
    km.CheckKeys({"frame", "value", "interpolation", "in", "out"});
    if (const Field* v = km.Require("frame"); v && Frame(*v, key.frame)) {
      const std::string spelt =
          v->node.Scalar() == FormatNumber(key.frame)
              ? "frame " + FormatNumber(key.frame)
              : "'" + v->node.Scalar() + "' is frame " + FormatNumber(key.frame) + ", which";
      if (previous && key.frame == *previous) {
        Error(*v, spelt + " is already keyed at line " + std::to_string(previousWhere->line) +
                      ": a frame takes one key");
        good = framesGood = false;
      } else if (previous && key.frame < *previous) {
        Error(*v, spelt + " comes before the previous key's frame " + FormatNumber(*previous) +
                      ": list keys in time order");
        good = framesGood = false;
      } else {
        previous = key.frame;
        previousWhere = v->where;
      }
    } else {
      good = framesGood = false;
    }
    std::optional<FreeFormDesc> keyState;
    if (const Field* v = km.Require("value")) {
      if (slot && !KeyValue(*v, *slot, track.target, key.value, keyState)) good = false;
      if (slot && keyState && !track.keys.empty() && track.state) {
        const std::vector<StateProblem> problems = MatchState(*track.state, *keyState);
        for (const StateProblem& p : problems) {
          std::string path = v->path;
          if (p.where == StateProblem::Where::Base) path += ".base";
          if (p.where == StateProblem::Where::Perturbation)
            path += ".perturbations[" + std::to_string(p.perturbation) + "]";
          Error(desc_.LocationOf(path), path, p.message);
        }
        if (!problems.empty()) good = false;
      }
    } else {
      good = false;
    }
    if (const Field* v = km.Get("interpolation"); v && InterpolationValue(*v, key.interpolation))
      heldOnly(*v, key.interpolation);
    const std::size_t curves = CurveCount(track.channels);
    for (const bool in : {true, false}) {
      const Field* h = km.Get(in ? "in" : "out");
      if (!h) continue;
      if (state) {
        Error(*h,
              "the keys of a freeform state take no handles: its bezier segments use "
              "automatic handles");
        good = false;
        continue;
      }
      KeyHandle handle;
      bool framesRight = false;
      if (HandleValue(*h, in, slot ? &*slot : nullptr, curves, handle, framesRight))
        (in ? key.in : key.out) = handle;
      else
        good = false;
      // Checked against the neighbouring keys below, whatever else was wrong with it.
      if (framesRight) (in ? inFields : outFields).back() = HandleSeen{*h, handle.frames};
    }
    if (keyState) {
      if (!track.state) track.state = *keyState;
      key.value = FlattenFreeForm(*keyState);
    }
    track.keys.push_back(std::move(key));
  }
  if (state && track.state) track.channels = FreeFormChannels(*track.state);
  if (framesGood) HandleChecks(inFields, outFields, track);
  if (!good || diagnostics_.size() != before) return;
  track.Prepare();
  TrackBuilt built{f.path, std::nullopt, track.canonical.starts_with("camera.")};
  if (slot->object && !slot->object->morph && !state)
    built.object = std::size_t(slot->object - desc_.objects.data());
  tracksBuilt_.push_back(std::move(built));
  clip_.tracks.push_back(std::move(track));
}

}  // namespace

ClipDesc LoadClipDescText(const std::string& text, const std::string& fileNameForMessages) {
  return Loader(fileNameForMessages).Load(text);
}

ClipDesc LoadClipDescFile(const std::string& path) {
  auto fail = [&](int error) {
    Diagnostic d;
    d.where.file = path;
    d.message = "cannot read the file: " + std::string(std::strerror(error));
    throw ConfigError({d});
  };
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) fail(errno);
  std::string text;
  char buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, n);
  const int error = std::ferror(file) ? errno : 0;
  std::fclose(file);
  if (error != 0) fail(error);
  return LoadClipDescText(text, path);
}

SceneDesc LoadSceneText(const std::string& text, const std::string& fileNameForMessages) {
  return LoadClipDescText(text, fileNameForMessages).scene;
}

SceneDesc LoadSceneFile(const std::string& path) { return LoadClipDescFile(path).scene; }

}  // namespace fm
