// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>

#include "solver/materials/von_mises.hpp"

using namespace crater;

TEST_CASE("radial return lands exactly on the yield surface", "[strength]") {
  const StrengthParameters steel{80e9, 0.345e9};
  const Eigen::Vector4d trial(1.0e9, -0.4e9, 0.3e9, -0.6e9);
  REQUIRE(vonMisesStress(trial, true) > steel.yield_stress);
  const auto result = radialReturn(trial, steel, true);
  CHECK(vonMisesStress(result.deviator, true) == Approx(steel.yield_stress).epsilon(1e-14));
  CHECK(result.plastic_strain_increment == Approx((vonMisesStress(trial, true) - steel.yield_stress) / (3 * 80e9)));
  // Elastic states are untouched.
  const Eigen::Vector4d elastic = trial * 0.1;
  CHECK(radialReturn(elastic, steel, true).deviator == elastic);
  CHECK(radialReturn(elastic, steel, true).plastic_strain_increment == 0);
}

TEST_CASE("the paper's yield check (no S_zz) raises the uniaxial-strain yield by about 9.5 %", "[strength]") {
  // Uniaxial strain along x: Sxx = 2 s, Syy = Szz = -s (deviatoric). Without Szz in J2 the
  // effective yield stress is sqrt(6 / 5) ~ 1.095 times higher.
  const Eigen::Vector4d s(2.0, -1.0, 0.0, -1.0);
  CHECK(vonMisesStress(s, true) / vonMisesStress(s, false) == Approx(std::sqrt(6.0 / 5.0)));
}

TEST_CASE("Jaumann rate of a rigid rotation keeps J2 (catches the rotation sign)", "[strength]") {
  // Rigid rotation with angular velocity omega: v = omega (-y, x), so L = [[0, -omega], [omega, 0]].
  // The stress co-rotates; its invariant J2 must stay constant. With the wrong sign of Omega
  // the stress rotates against the body, J2 still keeps, but the components go the wrong way:
  // check the components against the exact rotated tensor too.
  const double omega = 1e5, shear_modulus = 27.6e9;
  Eigen::Matrix2d gradient;
  gradient << 0, -omega, omega, 0;
  Eigen::Vector4d s(2e8, -1e8, 5e7, -1e8);
  const Eigen::Vector4d s0 = s;
  const double j2_start = secondInvariant(s, true);
  const int steps = 20000;
  const double total_angle = 0.5;  // radians
  const double dt = total_angle / omega / steps;
  for (int i = 0; i < steps; ++i) {  // midpoint rule
    const Eigen::Vector4d mid = s + 0.5 * dt * jaumannStressRate(gradient, s, shear_modulus);
    s += dt * jaumannStressRate(gradient, mid, shear_modulus);
  }
  CHECK(secondInvariant(s, true) == Approx(j2_start).epsilon(1e-8));
  // Exact: S(t) = R S0 R^T with R the rotation by omega t.
  const double c = std::cos(total_angle), sn = std::sin(total_angle);
  Eigen::Matrix2d r, m0;
  r << c, -sn, sn, c;
  m0 << s0[0], s0[2], s0[2], s0[1];
  const Eigen::Matrix2d exact = r * m0 * r.transpose();
  CHECK(s[0] == Approx(exact(0, 0)).epsilon(1e-6));
  CHECK(s[1] == Approx(exact(1, 1)).epsilon(1e-6));
  CHECK(s[2] == Approx(exact(0, 1)).epsilon(1e-6));
  CHECK(s[3] == Approx(s0[3]));
}

TEST_CASE("Jaumann rate of pure shear is 2 G times the deviatoric strain rate", "[strength]") {
  Eigen::Matrix2d gradient;
  gradient << 1.0, 0.0, 0.0, -1.0;  // exx = 1, eyy = -1, tr = 0
  const Eigen::Vector4d rate = jaumannStressRate(gradient, Eigen::Vector4d::Zero(), 10.0);
  CHECK(rate == Eigen::Vector4d(20.0, -20.0, 0.0, 0.0));
}
