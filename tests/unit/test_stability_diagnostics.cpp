// SPDX-License-Identifier: MIT
// Stability diagnostics against a brute-force evaluation on a jittered two-body set, and the same
// result for 1 and 2 threads.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "solver/metrics/stability_diagnostics.hpp"

using namespace crater;

TEST_CASE("stability sample equals brute force and does not depend on the thread count", "[metrics][stability]") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const double d = 1e-3;
  std::vector<Eigen::Vector2d> x;
  std::vector<double> rho;
  std::vector<std::int32_t> body, material;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 20; ++j) {
      const int b = i < 15 ? 0 : 1;  // two bodies side by side, touching at x = 15 d
      x.emplace_back((i + jitter(random)) * d, (j + jitter(random)) * d);
      rho.push_back(b == 0 ? 2700 * (1 + 0.1 * jitter(random)) : 7800 * (1 + 0.1 * jitter(random)));
      body.push_back(b);
      material.push_back(b);  // material index = body here
    }
  const std::vector<double> rho0{2700, 7800};
  VerletList list(2.0 * 1.5 * d, 0.6 * 1.5 * d);
  list.build(x);
  const StabilityView view{x.data(), rho.data(), body.data(), material.data(), x.size(), &list};
  omp_set_num_threads(1);
  const StabilitySample one = sampleStability(view, rho0);
  omp_set_num_threads(2);
  const StabilitySample two = sampleStability(view, rho0);

  double cross = INFINITY, same = INFINITY;
  std::vector<double> lo(2, INFINITY), hi(2, -INFINITY);
  for (std::size_t a = 0; a < x.size(); ++a) {
    for (std::size_t b = 0; b < x.size(); ++b) {
      if (a == b) continue;
      double& closest = body[a] == body[b] ? same : cross;
      closest = std::min(closest, (x[a] - x[b]).norm());
    }
    const auto m = static_cast<std::size_t>(material[a]);
    lo[m] = std::min(lo[m], rho[a] / rho0[m]);
    hi[m] = std::max(hi[m], rho[a] / rho0[m]);
  }
  CHECK(one.min_cross_body_distance == cross);
  CHECK(one.min_same_body_distance == same);
  CHECK(one.density_ratio_min == lo);
  CHECK(one.density_ratio_max == hi);
  CHECK(two.min_cross_body_distance == one.min_cross_body_distance);
  CHECK(two.min_same_body_distance == one.min_same_body_distance);
  CHECK(two.density_ratio_min == one.density_ratio_min);
  CHECK(two.density_ratio_max == one.density_ratio_max);

  // Extremes over samples keep the worst value and its time.
  StabilityExtremes extremes;
  addSample(extremes, one, 0.0);
  StabilitySample closer = one;
  closer.min_cross_body_distance *= 0.5;
  closer.density_ratio_max[1] += 1;
  addSample(extremes, closer, 2e-6);
  addSample(extremes, one, 3e-6);
  CHECK(extremes.worst.min_cross_body_distance == 0.5 * cross);
  CHECK(extremes.min_cross_body_time_s == 2e-6);
  CHECK(extremes.worst.density_ratio_max[1] == hi[1] + 1);
  CHECK(extremes.samples == 3);
  const auto json = stabilityJson(extremes, d, {"al", "steel"}, 1e-9, 5e-10, "every step");
  CHECK(json["min_cross_body_distance_over_d"].get<double>() == Approx(0.5 * cross / d));
  CHECK(json["dt_min_over_dt_start"].get<double>() == Approx(0.5));
  CHECK(json["density_ratio"]["steel"]["max"].get<double>() == hi[1] + 1);
}

TEST_CASE("momentum error is measured against sum m |v|, meaningful when the total momentum is zero", "[metrics][stability]") {
  const std::vector<double> m{1.0, 1.0};
  const std::vector<Eigen::Vector2d> v{{3.0, 0.0}, {-3.0, 0.0}};
  StabilityExtremes extremes;
  extremes.momentum_scale = momentumMagnitudeSum(m.data(), v.data(), 2);
  CHECK(extremes.momentum_scale == 6.0);
  addMomentum(extremes, {0.0, 0.0});
  CHECK(extremes.momentum_error_rel == 0.0);
  addMomentum(extremes, {6e-12, 0.0});
  CHECK(extremes.momentum_error_rel == Approx(1e-12));
}
