#pragma once
// What the benchmark programs share: reading their command lines, and the median time of a run.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace fm::bench {

// A command-line flag: "--name VALUE", where `read` takes the value and says whether it is
// acceptable, or a switch "--name" (`read` given nullptr).
struct Flag {
  std::string name;
  bool takesValue = true;
  std::function<bool(const char* value)> read;
};

// Reads argv[1..] against `flags`; an argument not starting with "--" goes to `positional`
// (refused when it is null). False on an unknown flag, a missing value or one `read` refuses.
inline bool ReadArgs(int argc, char** argv, const std::vector<Flag>& flags,
                     std::vector<std::string>* positional = nullptr) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--", 0) != 0) {
      if (!positional) return false;
      positional->push_back(a);
      continue;
    }
    const auto flag =
        std::find_if(flags.begin(), flags.end(), [&](const Flag& f) { return f.name == a; });
    if (flag == flags.end()) return false;
    const char* value = nullptr;
    if (flag->takesValue) {
      if (i + 1 >= argc) return false;
      value = argv[++i];
    }
    if (!flag->read(value)) return false;
  }
  return true;
}

// "--size WxH", both at least 1.
inline Flag SizeFlag(int& width, int& height) {
  return {"--size", true, [&width, &height](const char* v) {
            return std::sscanf(v, "%dx%d", &width, &height) == 2 && width >= 1 && height >= 1;
          }};
}

// An integer in [least, 2^30], the whole of `v`.
inline bool ReadInt(const char* v, int& out, int least) {
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (end == v || *end != '\0' || n < least || n > 1L << 30) return false;
  out = int(n);
  return true;
}

// "--name N", an integer at least `least`.
inline Flag IntFlag(std::string name, int& out, int least) {
  return {std::move(name), true, [&out, least](const char* v) { return ReadInt(v, out, least); }};
}

// "--name X", a number accepted by `ok`.
inline Flag NumberFlag(std::string name, double& out, bool (*ok)(double)) {
  return {std::move(name), true, [&out, ok](const char* v) {
            char* end = nullptr;
            const double x = std::strtod(v, &end);
            if (end == v || *end != '\0' || !ok(x)) return false;
            out = x;
            return true;
          }};
}

// A switch: "--name" sets `to` to `value`.
inline Flag Switch(std::string name, bool& to, bool value = true) {
  return {std::move(name), false, [&to, value](const char*) {
            to = value;
            return true;
          }};
}

// The wall-clock time of one run, in milliseconds.
template <class Run> double ElapsedMs(const Run& run) {
  const auto t0 = std::chrono::steady_clock::now();
  run();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Runs `run` once to warm up, then `repeat` times; the median wall time in milliseconds.
template <class Run> double MedianMs(int repeat, const Run& run) {
  std::vector<double> ms;
  for (int r = 0; r <= repeat; ++r) {
    const double elapsed = ElapsedMs(run);
    if (r > 0) ms.push_back(elapsed);
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// FNV-1a over `size` bytes from `data`, going on from `hash`: equal hashes of two builds' outputs
// say they are the same bits.
inline std::uint64_t Fnv1a(const void* data, std::size_t size,
                           std::uint64_t hash = 1469598103934665603ull) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k) {
    hash ^= bytes[k];
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace fm::bench
