#include "core/texture.h"

#include <algorithm>

namespace fm {

std::vector<int> HalfEdgeTwins(const std::vector<std::array<int, 3>>& triangles) {
  struct HalfEdge {
    int lo, hi, h;
  };
  std::vector<HalfEdge> all;
  all.reserve(triangles.size() * 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const int a = triangles[t][std::size_t(e)], b = triangles[t][std::size_t((e + 1) % 3)];
      all.push_back({std::min(a, b), std::max(a, b), int(3 * t) + e});
    }
  std::sort(all.begin(), all.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.h < y.h;
  });
  std::vector<int> twins(all.size(), -1);
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].lo == all[i].lo && all[j].hi == all[i].hi) ++j;
    if (j - i == 2) {
      const int h0 = all[i].h, h1 = all[i + 1].h;
      // Opposite directions: the edges' first corners differ.
      if (triangles[std::size_t(h0 / 3)][std::size_t(h0 % 3)] !=
          triangles[std::size_t(h1 / 3)][std::size_t(h1 % 3)]) {
        twins[std::size_t(h0)] = h1;
        twins[std::size_t(h1)] = h0;
      }
    }
    i = j;
  }
  return twins;
}

}  // namespace fm
