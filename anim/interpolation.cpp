#include "anim/interpolation.h"

#include <cmath>
#include <numbers>

namespace fm {
namespace {

constexpr double kPi = std::numbers::pi;

// tⁿ by repeated multiplication, exact for the small n of quad to quint.
double PowerIn(int n, double t) {
  double r = 1.0;
  for (int i = 0; i < n; ++i) r *= t;
  return r;
}

// Penner's four parabolic arcs; bounce_in and bounce_in_out are made from it.
double BounceOut(double t) {
  constexpr double n1 = 7.5625, d1 = 2.75;
  if (t < 1.0 / d1) return n1 * t * t;
  if (t < 2.0 / d1) {
    t -= 1.5 / d1;
    return n1 * t * t + 0.75;
  }
  if (t < 2.5 / d1) {
    t -= 2.25 / d1;
    return n1 * t * t + 0.9375;
  }
  t -= 2.625 / d1;
  return n1 * t * t + 0.984375;
}

int PowerOf(Easing e) {
  switch (e) {
    case Easing::Quad:
      return 2;
    case Easing::Cubic:
      return 3;
    case Easing::Quart:
      return 4;
    case Easing::Quint:
      return 5;
    default:
      return 0;
  }
}

struct Named {
  std::string name;
  Interpolation interpolation;
};

const std::vector<Named>& Table() {
  static const std::vector<Named> table = [] {
    std::vector<Named> t = {{"constant", {InterpolationMode::Constant}},
                            {"linear", {InterpolationMode::Linear}},
                            {"bezier", {InterpolationMode::Bezier}}};
    const std::pair<const char*, Easing> easings[] = {
        {"sine", Easing::Sine},      {"quad", Easing::Quad},   {"cubic", Easing::Cubic},
        {"quart", Easing::Quart},    {"quint", Easing::Quint}, {"expo", Easing::Expo},
        {"circ", Easing::Circ},      {"back", Easing::Back},   {"bounce", Easing::Bounce},
        {"elastic", Easing::Elastic}};
    const std::pair<const char*, EaseSide> sides[] = {
        {"_in", EaseSide::In}, {"_out", EaseSide::Out}, {"_in_out", EaseSide::InOut}};
    for (const auto& [easingName, easing] : easings)
      for (const auto& [sideName, side] : sides)
        t.push_back({std::string(easingName) + sideName, {InterpolationMode::Ease, easing, side}});
    return t;
  }();
  return table;
}

}  // namespace

// Penner's equations with begin 0, change 1, duration 1.
double Ease(Easing easing, EaseSide side, double t) {
  switch (easing) {
    case Easing::Sine:
      switch (side) {
        case EaseSide::In:
          return 1.0 - std::cos(t * kPi / 2.0);
        case EaseSide::Out:
          return std::sin(t * kPi / 2.0);
        case EaseSide::InOut:
          return -(std::cos(kPi * t) - 1.0) / 2.0;
      }
      break;
    case Easing::Quad:
    case Easing::Cubic:
    case Easing::Quart:
    case Easing::Quint: {
      const int n = PowerOf(easing);
      switch (side) {
        case EaseSide::In:
          return PowerIn(n, t);
        case EaseSide::Out:
          return 1.0 - PowerIn(n, 1.0 - t);
        case EaseSide::InOut:
          return t < 0.5 ? PowerIn(n - 1, 2.0) * PowerIn(n, t)
                         : 1.0 - PowerIn(n, 2.0 - 2.0 * t) / 2.0;
      }
      break;
    }
    case Easing::Expo:
      // Penner's special cases at the ends: 2^-10 would otherwise be left at t = 0.
      switch (side) {
        case EaseSide::In:
          return t == 0.0 ? 0.0 : std::exp2(10.0 * t - 10.0);
        case EaseSide::Out:
          return t == 1.0 ? 1.0 : 1.0 - std::exp2(-10.0 * t);
        case EaseSide::InOut:
          if (t == 0.0 || t == 1.0) return t;
          return t < 0.5 ? std::exp2(20.0 * t - 10.0) / 2.0
                         : (2.0 - std::exp2(-20.0 * t + 10.0)) / 2.0;
      }
      break;
    case Easing::Circ:
      switch (side) {
        case EaseSide::In:
          return 1.0 - std::sqrt(1.0 - t * t);
        case EaseSide::Out:
          return std::sqrt(1.0 - (t - 1.0) * (t - 1.0));
        case EaseSide::InOut:
          return t < 0.5 ? (1.0 - std::sqrt(1.0 - 4.0 * t * t)) / 2.0
                         : (std::sqrt(1.0 - (2.0 - 2.0 * t) * (2.0 - 2.0 * t)) + 1.0) / 2.0;
      }
      break;
    case Easing::Back: {
      const double s = kBackOvershoot;
      switch (side) {
        case EaseSide::In:
          return t * t * ((s + 1.0) * t - s);
        case EaseSide::Out: {
          const double u = t - 1.0;
          return u * u * ((s + 1.0) * u + s) + 1.0;
        }
        case EaseSide::InOut: {
          const double s2 = s * 1.525;
          if (t < 0.5) {
            const double u = 2.0 * t;
            return u * u * ((s2 + 1.0) * u - s2) / 2.0;
          }
          const double u = 2.0 * t - 2.0;
          return (u * u * ((s2 + 1.0) * u + s2) + 2.0) / 2.0;
        }
      }
      break;
    }
    case Easing::Bounce:
      switch (side) {
        case EaseSide::In:
          return 1.0 - BounceOut(1.0 - t);
        case EaseSide::Out:
          return BounceOut(t);
        case EaseSide::InOut:
          return t < 0.5 ? (1.0 - BounceOut(1.0 - 2.0 * t)) / 2.0
                         : (1.0 + BounceOut(2.0 * t - 1.0)) / 2.0;
      }
      break;
    case Easing::Elastic: {
      // Amplitude 1 (the change), so the phase shift is a quarter period.
      if (t == 0.0 || t == 1.0) return t;
      switch (side) {
        case EaseSide::In: {
          const double p = kElasticPeriod, s = p / 4.0, u = t - 1.0;
          return -(std::exp2(10.0 * u) * std::sin((u - s) * 2.0 * kPi / p));
        }
        case EaseSide::Out: {
          const double p = kElasticPeriod, s = p / 4.0;
          return std::exp2(-10.0 * t) * std::sin((t - s) * 2.0 * kPi / p) + 1.0;
        }
        case EaseSide::InOut: {
          const double p = kElasticPeriod * 1.5, s = p / 4.0, u = 2.0 * t - 1.0;
          if (u < 0.0) return -0.5 * std::exp2(10.0 * u) * std::sin((u - s) * 2.0 * kPi / p);
          return 0.5 * std::exp2(-10.0 * u) * std::sin((u - s) * 2.0 * kPi / p) + 1.0;
        }
      }
      break;
    }
  }
  return t;
}

double SegmentFraction(Interpolation interpolation, double t) {
  switch (interpolation.mode) {
    case InterpolationMode::Constant:
      return 0.0;
    case InterpolationMode::Linear:
    case InterpolationMode::Bezier:
      return t;
    case InterpolationMode::Ease:
      return Ease(interpolation.easing, interpolation.side, t);
  }
  return t;
}

const std::vector<std::string>& InterpolationNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Named& e : Table()) n.push_back(e.name);
    return n;
  }();
  return names;
}

std::optional<Interpolation> InterpolationFromName(std::string_view name) {
  for (const Named& e : Table())
    if (e.name == name) return e.interpolation;
  return std::nullopt;
}

std::string InterpolationName(Interpolation interpolation) {
  for (const Named& e : Table())
    if (e.interpolation.mode == interpolation.mode &&
        (interpolation.mode != InterpolationMode::Ease || e.interpolation == interpolation))
      return e.name;
  return "linear";
}

double BezierAt(double p0, double p1, double p2, double p3, double u) {
  auto lerp = [u](double a, double b) { return a + (b - a) * u; };
  const double a = lerp(p0, p1), b = lerp(p1, p2), c = lerp(p2, p3);
  const double d = lerp(a, b), e = lerp(b, c);
  return lerp(d, e);
}

double BezierParameterAt(double x0, double x1, double x2, double x3, double frame) {
  if (!(frame > x0)) return 0.0;
  if (!(frame < x3)) return 1.0;
  // x(u) is nondecreasing: keep a bracket and take Newton steps that stay inside it, bisecting
  // otherwise. A fixed number of steps keeps the result the same on every machine.
  double lo = 0.0, hi = 1.0;
  double u = (frame - x0) / (x3 - x0);
  for (int i = 0; i < 100; ++i) {
    const double x = BezierAt(x0, x1, x2, x3, u);
    if (x == frame) return u;
    if (x < frame)
      lo = u;
    else
      hi = u;
    if (!(hi > lo) || hi - lo <= 1e-17) break;
    // dx/du: three times the quadratic Bézier of the control differences.
    const double d0 = x1 - x0, d1 = x2 - x1, d2 = x3 - x2;
    const double da = d0 + (d1 - d0) * u, db = d1 + (d2 - d1) * u;
    const double d = 3.0 * (da + (db - da) * u);
    double next = d > 0.0 ? u - (x - frame) / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == u) break;
    u = next;
  }
  return u;
}

double BezierSegment::ValueAt(double frame) const {
  double a = outFrames, b = -inFrames;
  double oa = outValue, ib = inValue;
  const double length = f1 - f0;
  if (a + b > length && a + b > 0.0) {
    const double k = length / (a + b);
    a *= k;
    b *= k;
    oa *= k;
    ib *= k;
  }
  const double u = BezierParameterAt(f0, f0 + a, f1 - b, f1, frame);
  return BezierAt(v0, v0 + oa, v1 + ib, v1, u);
}

}  // namespace fm
