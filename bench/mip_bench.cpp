// What one trilinear read costs: MipTexture::Sample on a 512×256 texture (the size of the clips'
// gradient checker) at a fixed set of random coordinates and footprints of the kinds the texture
// pass asks for: coordinates over three repeats across and two down, footprints from a quarter of
// a texel to 16 texels (log-uniform), every fourth one clamped down. Being random, its reads miss
// the cache more than a frame's, whose neighbouring pixels read neighbouring texels. Prints the
// best time a sample over the runs and a hash of the colours (equal hashes: the same bits).
//
// Usage: mip_bench [--samples N] [--repeat N]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "bench/bench_args.h"
#include "core/mip_texture.h"

namespace {

// SplitMix64: the same numbers on every platform.
struct Numbers {
  std::uint64_t state;
  double Next() {  // in [0, 1)
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return double((z ^ (z >> 31)) >> 11) * 0x1p-53;
  }
};

struct Query {
  double s, t, dsdx, dtdx, dsdy, dtdy;
  fm::TextureWrap tWrap;
};

}  // namespace

int main(int argc, char** argv) {
  int samples = 50000, repeat = 100;
  const std::vector<fm::bench::Flag> flags = {fm::bench::IntFlag("--samples", samples, 1),
                                              fm::bench::IntFlag("--repeat", repeat, 1)};
  if (!fm::bench::ReadArgs(argc, argv, flags)) {
    std::fprintf(stderr, "usage: mip_bench [--samples N] [--repeat N]\n");
    return 2;
  }
  const int width = 512, height = 256;
  std::vector<float> rgb(std::size_t(width) * height * 3);
  Numbers numbers{7};
  for (float& value : rgb) value = float(numbers.Next());
  const fm::MipTexture texture(width, height, rgb);

  std::vector<Query> queries(static_cast<std::size_t>(samples));
  for (std::size_t k = 0; k < queries.size(); ++k) {
    Query& q = queries[k];
    q.s = 3.0 * numbers.Next();
    q.t = 2.0 * numbers.Next();
    const double texels = std::exp2(-2.0 + 6.0 * numbers.Next());  // 1/4 to 16
    const double angle = 6.283185307179586 * numbers.Next();
    q.dsdx = texels / width * std::cos(angle);
    q.dtdx = texels / height * std::sin(angle);
    q.dsdy = -texels / width * std::sin(angle);
    q.dtdy = texels / height * std::cos(angle);
    q.tWrap = k % 4 == 0 ? fm::TextureWrap::Clamp : fm::TextureWrap::Periodic;
  }

  std::vector<fm::Vec3<double>> colours(queries.size());
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    const double ms = fm::bench::ElapsedMs([&] {
      for (std::size_t k = 0; k < queries.size(); ++k) {
        const Query& q = queries[k];
        colours[k] = texture.Sample(q.s, q.t, q.dsdx, q.dtdx, q.dsdy, q.dtdy,
                                    fm::TextureWrap::Periodic, q.tWrap);
      }
    });
    best = std::min(best, ms);
  }
  const std::uint64_t hash = fm::bench::Fnv1a(colours.data(), colours.size() * sizeof(colours[0]));
  std::printf("MipTexture::Sample, %dx%d, %d samples, best of %d: %.1f ns a sample\n", width,
              height, samples, repeat, 1e6 * best / double(samples));
  std::printf("  hash of the colours  %016llx\n", (unsigned long long)hash);
  return 0;
}
