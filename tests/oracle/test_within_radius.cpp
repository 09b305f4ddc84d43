// SPDX-License-Identifier: MIT
// Candidate compaction (the pair loop's cut-off test, the Verlet build's skin test) against a
// plain loop: the same candidates, in the same order, for every run length around the vector width.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "solver/neighbours/within_radius.hpp"

using namespace crater;

namespace {

struct Points {
  std::vector<double> xy, x, y;  // interleaved, and split
  std::vector<std::int32_t> index;
};

// n candidates in a 13 x 13 square around (0, 0), tested against radius^2 = 25: about half fall
// outside, every 7th lies exactly on the circle at (3, -4) (r^2 = 25 in exact arithmetic, so it
// must not be kept), and every 11th on the centre itself.
Points makePoints(int n, std::mt19937_64& random) {
  std::uniform_real_distribution<double> uniform(-6.5, 6.5);
  Points p;
  for (int k = 0; k < n; ++k) {
    double x = uniform(random), y = uniform(random);
    if (k % 7 == 3) x = 3, y = -4;  // r^2 = 25 exactly: not kept (strictly inside only)
    if (k % 11 == 5) x = 0, y = 0;  // on the centre
    p.xy.push_back(x);
    p.xy.push_back(y);
    p.x.push_back(x);
    p.y.push_back(y);
    p.index.push_back(static_cast<std::int32_t>(k));
  }
  return p;
}

}  // namespace

TEST_CASE("keepWithinGathered keeps exactly the candidates inside, in order", "[neighbours]") {
  std::mt19937_64 random(7);
  const double radius2 = 25.0;
  for (int n = 0; n <= 70; ++n) {
    const Points p = makePoints(n, random);
    // Gather through a shuffled index list, as the pair loop does.
    std::vector<std::int32_t> candidates = p.index;
    std::shuffle(candidates.begin(), candidates.end(), random);
    const int room = (n + 7) / 8 * 8;
    std::vector<std::int32_t> b(static_cast<std::size_t>(room));
    std::vector<double> dx(static_cast<std::size_t>(room)), dy(static_cast<std::size_t>(room)),
        r2(static_cast<std::size_t>(room));
    const int count = keepWithinGathered(candidates.data(), n, p.xy.data(), 0.0, 0.0, radius2, b.data(), dx.data(),
                                         dy.data(), r2.data());
    std::vector<std::int32_t> expected;
    for (const auto j : candidates) {
      const double ex = -p.xy[2 * static_cast<std::size_t>(j)], ey = -p.xy[2 * static_cast<std::size_t>(j) + 1];
      if (ex * ex + ey * ey < radius2) expected.push_back(j);
    }
    INFO("n = " << n);
    REQUIRE(count == static_cast<int>(expected.size()));
    for (int m = 0; m < count; ++m) {
      const auto j = static_cast<std::size_t>(expected[static_cast<std::size_t>(m)]);
      REQUIRE(b[static_cast<std::size_t>(m)] == expected[static_cast<std::size_t>(m)]);
      REQUIRE(dx[static_cast<std::size_t>(m)] == -p.xy[2 * j]);
      REQUIRE(dy[static_cast<std::size_t>(m)] == -p.xy[2 * j + 1]);
      const double ex = dx[static_cast<std::size_t>(m)], ey = dy[static_cast<std::size_t>(m)];
      REQUIRE(r2[static_cast<std::size_t>(m)] == Approx(ex * ex + ey * ey).epsilon(1e-15));
    }
  }
}

TEST_CASE("keepWithinContiguous keeps the candidates inside but never self, in order", "[neighbours]") {
  std::mt19937_64 random(11);
  const double radius2 = 25.0;
  for (int n = 0; n <= 70; ++n) {
    const Points p = makePoints(n, random);
    const std::int32_t self = n > 0 ? n / 2 : -1;
    std::vector<std::int32_t> out(static_cast<std::size_t>(n) + 1, -99);
    const std::size_t kept = keepWithinContiguous(p.x.data(), p.y.data(), p.index.data(), static_cast<std::size_t>(n),
                                                  0.0, 0.0, radius2, self, out.data());
    std::vector<std::int32_t> expected;
    for (int k = 0; k < n; ++k)
      if (p.x[static_cast<std::size_t>(k)] * p.x[static_cast<std::size_t>(k)] +
                  p.y[static_cast<std::size_t>(k)] * p.y[static_cast<std::size_t>(k)] <
              radius2 &&
          k != self)
        expected.push_back(k);
    INFO("n = " << n);
    REQUIRE(kept == expected.size());
    for (std::size_t m = 0; m < kept; ++m) REQUIRE(out[m] == expected[m]);
    REQUIRE(out[static_cast<std::size_t>(n)] == -99);  // nothing written past the run
  }
}
