// The only file that includes yaml-cpp: YAML text to validated description structs.
#include "anim/scene_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <string_view>
#include <vector>

#include "anim/scene_build.h"
#include "core/bounds.h"
#include "core/free_form.h"

namespace fm {
namespace {

using Names = std::vector<std::string_view>;

// ---- Words and numbers in messages

char Lower(char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; }

// Optimal string alignment distance (an adjacent swap is one edit), ignoring case.
int EditDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = int(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = int(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = Lower(a[i - 1]) == Lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && Lower(a[i - 1]) == Lower(b[j - 2]) &&
          Lower(a[i - 2]) == Lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

// The candidate nearest to `word`, if it is near enough to be a plausible slip; else empty.
std::string_view Nearest(std::string_view word, const Names& candidates) {
  const int limit = word.size() <= 3 ? 1 : word.size() <= 8 ? 2 : 3;
  std::string_view best;
  int bestDistance = limit + 1;
  for (std::string_view c : candidates) {
    const int d = EditDistance(word, c);
    if (d < bestDistance && d < int(c.size())) {
      best = c;
      bestDistance = d;
    }
  }
  return best;
}

std::string DidYouMean(std::string_view word, const Names& candidates) {
  const std::string_view s = Nearest(word, candidates);
  return s.empty() ? std::string() : " (did you mean '" + std::string(s) + "'?)";
}

std::string JoinNames(const Names& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
    s += names[i];
  }
  return s;
}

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

// ---- Shapes and their keys

struct ShapeInfo {
  std::string_view name;
  std::string_view withArticle;
  ShapeKind kind;
  Names params;
  Names required;
};

const std::vector<ShapeInfo>& Shapes() {
  static const std::vector<ShapeInfo> shapes = {
      {"sphere", "a sphere", ShapeKind::Sphere, {"center", "radius"}, {"radius"}},
      {"ellipsoid", "an ellipsoid", ShapeKind::Ellipsoid, {"center", "radii"}, {"radii"}},
      {"plane", "a plane", ShapeKind::Plane, {"normal", "offset"}, {"normal"}},
      {"cylinder", "a cylinder", ShapeKind::Cylinder, {"center", "axis", "radius"}, {"radius"}},
      {"cone", "a cone", ShapeKind::Cone, {"apex", "axis", "angle"}, {"angle"}},
      {"paraboloid",
       "a paraboloid",
       ShapeKind::Paraboloid,
       {"vertex", "axis", "radius"},
       {"radius"}},
      {"hyperboloid",
       "a hyperboloid",
       ShapeKind::Hyperboloid,
       {"center", "axis", "radius", "height", "sheets"},
       {"radius", "height"}},
  };
  return shapes;
}

Names AllShapeParams() {
  Names all;
  for (const ShapeInfo& s : Shapes())
    for (std::string_view p : s.params)
      if (std::find(all.begin(), all.end(), p) == all.end()) all.push_back(p);
  return all;
}

Names Concat(Names a, const Names& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// ---- The reader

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

  SceneDesc Load(const std::string& text);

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
  void CrossCheck();

  std::string file_;
  SceneDesc desc_;
  std::vector<Diagnostic> diagnostics_;
  struct Use {
    std::string name;
    Field field;
  };
  std::vector<Use> materialUses_;
  std::vector<std::optional<Field>> objectNameFields_;  // per object; nullopt: default name
};

MapReader::MapReader(Loader& loader, const Field& map) : loader_(loader), self_(map) {
  for (auto it = map.node.begin(); it != map.node.end(); ++it) {
    const YAML::Node& k = it->first;
    const YAML::Node& v = it->second;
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

SceneDesc Loader::Load(const std::string& text) {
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
  return std::move(desc_);
}

void Loader::Root(const Field& root) {
  if (!root.node.IsMap()) {
    Error(root, "expected a map of scene settings at the top level, got " + Describe(root.node));
    return;
  }
  MapReader m(*this, root);
  m.CheckKeys({"format", "image", "background", "background_alpha", "camera", "lights", "materials",
               "objects"});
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
    Object(Element(f, i, f.node[i]), i, object);
    desc_.objects.push_back(std::move(object));
  }
}

void Loader::Object(const Field& f, std::size_t index, ObjectDesc& out) {
  out.name = "object" + std::to_string(index);
  out.where = f.where;
  objectNameFields_.emplace_back();
  if (!IsMap(f, "an object map")) return;
  MapReader m(*this, f);
  m.CheckKeys({"name", "material", "translate", "rotate", "scale", "bounds", "freeform"});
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
    for (std::size_t i = 0; i < list->node.size(); ++i) {
      const Field e = Element(*list, i, list->node[i]);
      PerturbationDesc p;
      p.where = e.where;
      p.shape.where = e.where;
      if (IsMap(e, "a perturbation map")) {
        MapReader pm(*this, e);
        Shape(pm, p.shape, true);
        if (const Field* v = pm.Require("factor")) Number(*v, p.factor);
      }
      out.perturbations.push_back(p);
    }
  }
}

void Loader::Shape(MapReader& m, ShapeDesc& out, bool perturbation) {
  Names common = {"translate", "rotate", "scale"};
  if (perturbation) {
    common.push_back("factor");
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
}

}  // namespace

SceneDesc LoadSceneText(const std::string& text, const std::string& fileNameForMessages) {
  return Loader(fileNameForMessages).Load(text);
}

SceneDesc LoadSceneFile(const std::string& path) {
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
  return LoadSceneText(text, path);
}

}  // namespace fm
