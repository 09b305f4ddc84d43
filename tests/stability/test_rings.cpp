// SPDX-License-Identifier: MIT
// Colliding elastic rings (Gray, Monaghan and Swift 2001), with and without artificial stress: the
// classic tensile-instability test, at the scene's own resolution (d = 1 mm, ten particles across
// each ring, as Gray et al.). With artificial stress the rings must meet every bound and bounce;
// without it they must still run (finite, conservative) but pair up, interpenetrate and stop:
// that difference is what artificial stress buys.
#include "stability_support.hpp"

using namespace crater;
using namespace crater::test;

namespace {

struct RingsRun {
  nlohmann::json stability;
  double rebound_kinetic_fraction = 0;  // largest kinetic energy after its minimum, over the initial
};

RingsRun runRings(const std::string& name, const std::vector<std::string>& set = {}) {
  const Scene scene = loadStabilityScene(name, set);
  const RunResult result = runStability(scene, name);
  RingsRun run{result.record["stability"]};
  const auto& s = run.stability;
  INFO(name << " stability " << s.dump());
  REQUIRE(result.ok);
  CHECK(s["dt_min_over_dt_start"].get<double>() >= 1e-3);
  CHECK(s["energy_error_rel"].get<double>() < 0.01);
  CHECK(s["momentum_error_rel_to_sum_mv"].get<double>() < 1e-10);  // total momentum is zero: scale sum m |v|
  const auto& snapshots = result.record["diagnostics"]["snapshots"];
  const double k0 = snapshots[0]["kinetic_j_per_m"].get<double>();
  double k_min = k0;
  for (const auto& snapshot : snapshots) {
    const double k = snapshot["kinetic_j_per_m"].get<double>();
    k_min = std::min(k_min, k);
    if (k > k_min) run.rebound_kinetic_fraction = std::max(run.rebound_kinetic_fraction, k / k0);
  }
  return run;
}

}  // namespace

TEST_CASE("stability: colliding elastic rings with and without artificial stress", "[stability][rings]") {
  const Scene scene = loadStabilityScene("rings-artificial-stress", {});
  const RingsRun with = runRings("rings-artificial-stress");
  const RingsRun without = runRings("rings-no-artificial-stress");
  const double clump_with = with.stability["min_same_body_distance_over_d"].get<double>();
  const double clump_without = without.stability["min_same_body_distance_over_d"].get<double>();
  const double cross_with = with.stability["min_cross_body_distance_over_d"].get<double>();
  const double cross_without = without.stability["min_cross_body_distance_over_d"].get<double>();
  INFO("min same-body pair distance / d: with " << clump_with << ", without " << clump_without
       << "; min cross-body distance / d: with " << cross_with << ", without " << cross_without
       << "; rebound kinetic energy / initial: with " << with.rebound_kinetic_fraction << ", without "
       << without.rebound_kinetic_fraction);
  // With artificial stress: no interpenetration, no pairing, density in the elastic range, a rebound.
  CHECK(cross_with >= 0.3);
  CHECK(clump_with >= 0.5);
  const auto& density = with.stability["density_ratio"]["gray_rubber"];
  const double closing_speed = (scene.bodies[0].velocity - scene.bodies[1].velocity).norm();
  CHECK(density["min"].get<double>() > 1.0 / (scene.h_over_d * scene.h_over_d));
  CHECK(density["max"].get<double>() < hugoniotCompressionBound(scene.materials[0], closing_speed));
  CHECK(with.rebound_kinetic_fraction > 0.5);
  // Without it: the tensile instability pairs particles, the rings tear and stay together.
  CHECK(clump_without < 0.5 * clump_with);
  CHECK(cross_without < cross_with);
  CHECK(without.rebound_kinetic_fraction < 0.25);
}

TEST_CASE("stability: colliding rings stay mirror-symmetric while they are in compression", "[stability][rings]") {
  // Mirror symmetry about y = 0 holds to rounding (1e-9 d at 150 us) while the rings compress; once
  // they separate (200-250 us) the rounding-level asymmetry grows by 1e4 in 50 us to 0.7 d: the
  // separation is a bifurcation (which pair lets go first), so symmetry is only checked up to it.
  const RingsRun run = runRings("rings-artificial-stress", {"/end_time/value=150", "/output/snapshots/value=[0,50,100,150]"});
  REQUIRE(run.stability["mirror_mismatch_max_over_d"].is_number());
  CHECK(run.stability["mirror_mismatch_max_over_d"].get<double>() < 1e-6);
}
