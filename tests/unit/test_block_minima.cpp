// SPDX-License-Identifier: MIT
// crater_bench's block-minima estimator (bench/block_minima.hpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>

#include "bench/block_minima.hpp"

using crater::bench::blockMinima;

TEST_CASE("block minima of identical runs is one run's stepping time", "[bench]") {
  const std::vector<double> run{0.3, 0.1, 0.2, 0.4};
  const auto minima = blockMinima({run, run, run}, 0.25);
  CHECK(minima.seconds == Approx(1.0));
  CHECK(minima.blocks == 3);  // {0.3}, {0.1, 0.2}, {0.4}
}

TEST_CASE("block minima takes each block from its least disturbed run", "[bench]") {
  // A burst of foreign load slows the second half of run a and the first half of run b.
  const std::vector<double> a{1, 1, 5, 5}, b{5, 5, 1, 1};
  const auto minima = blockMinima({a, b}, 2.0);
  CHECK(minima.blocks == 3);  // {1, 1}, {5}, {5} by the first run
  CHECK(minima.seconds == Approx(4.0));
  // Never above the fastest whole run, never below the sum of per-step minima.
  CHECK(minima.seconds <= 12.0);
  CHECK(minima.seconds >= 4.0);
}

TEST_CASE("block minima: blocks follow the first run, a long step is a block of its own", "[bench]") {
  const std::vector<double> a{0.05, 0.05, 0.5, 0.05}, b{0.04, 0.07, 0.6, 0.01};
  const auto minima = blockMinima({a, b}, 0.1);
  CHECK(minima.blocks == 3);  // {0.05, 0.05}, {0.5}, {0.05}
  CHECK(minima.seconds == Approx(0.1 + 0.5 + 0.01));
}

TEST_CASE("block minima of no runs or no steps is zero", "[bench]") {
  CHECK(blockMinima({}, 0.1).blocks == 0);
  const auto empty = blockMinima({{}, {}}, 0.1);
  CHECK(empty.seconds == 0.0);
  CHECK(empty.blocks == 0);
}

TEST_CASE("block minima lies between the per-step minima and the fastest whole run", "[bench]") {
  // Seeded pseudo-random step times (a linear congruential sequence: same numbers on every machine).
  std::uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return 0.001 + 0.02 * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<std::vector<double>> runs(3, std::vector<double>(50));
    for (auto& run : runs)
      for (double& t : run) t = next();
    double per_step = 0, fastest_run = 1e300;
    for (std::size_t k = 0; k < 50; ++k) per_step += std::min({runs[0][k], runs[1][k], runs[2][k]});
    for (const auto& run : runs) {
      double total = 0;
      for (const double t : run) total += t;
      fastest_run = std::min(fastest_run, total);
    }
    const auto minima = blockMinima(runs, 0.05);
    CHECK(minima.seconds >= per_step - 1e-12);
    CHECK(minima.seconds <= fastest_run + 1e-12);
    CHECK(minima.blocks > 1);
  }
}
