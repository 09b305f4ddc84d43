// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "solver/materials/mie_gruneisen.hpp"

using crater::mieGruneisen;
using crater::MieGruneisenParameters;

namespace {
const MieGruneisenParameters kAluminium{2785, 5328, 1.338, 2.0};
}

TEST_CASE("Mie-Grueneisen at the reference state", "[eos]") {
  const auto state = mieGruneisen(kAluminium, 2785, 0);
  CHECK(state.pressure == 0.0);
  CHECK(state.sound_speed == Approx(5328));
}

TEST_CASE("Mie-Grueneisen against hand-computed points", "[eos]") {
  // a0 = 2785 * 5328^2 = 79.05942144 GPa; b0 = a0 (1 + 2 * 0.338) = 132.50359033 GPa;
  // c0' = a0 (2 * 0.338 + 3 * 0.338^2) = 80.54036252 GPa.
  // rho = 1.1 rho0, e = 0: mu = 0.1; pH = 7.905942144 + 1.325035903 + 0.080540363 = 9.31151771 GPa;
  // p = (1 - 0.1) pH = 8.38036657 GPa.
  CHECK(mieGruneisen(kAluminium, 1.1 * 2785, 0).pressure == Approx(8.38036657e9).epsilon(1e-8));
  // rho = 0.95 rho0: mu = -0.05, pH = a0 mu = -3.953 GPa; p = (1 + 0.05) pH = -4.15061963 GPa.
  CHECK(mieGruneisen(kAluminium, 0.95 * 2785, 0).pressure == Approx(-4.15061963e9).epsilon(1e-8));
  // Thermal part alone: Gamma0 rho0 e = 2 * 2785 * 1e5 = 0.557 GPa.
  CHECK(mieGruneisen(kAluminium, 2785, 1e5).pressure == Approx(0.557e9).epsilon(1e-12));
}

TEST_CASE("Mie-Grueneisen on the shock Hugoniot of a symmetric plate impact", "[eos]") {
  // up = v/2, Us = c0 + s up, rho = rho0 Us / (Us - up), e = up^2 / 2, exact pH = rho0 Us up
  // (physics.md: Al-Al 2.31 / 8.35 / 18.6 / 31.9 GPa). The EOS's cubic expansion of the linear
  // Us-up Hugoniot undershoots it as mu grows: these bounds are that truncation error, measured.
  struct Point {
    double v, bound;
  };
  for (const Point point : {Point{300, 0.001}, Point{1000, 0.008}, Point{2000, 0.029}, Point{3100, 0.061}}) {
    const double up = point.v / 2, us = 5328 + 1.338 * up;
    const double rho = 2785 * us / (us - up);
    const double exact = 2785 * us * up;
    const double p = mieGruneisen(kAluminium, rho, 0.5 * up * up).pressure;
    INFO("v = " << point.v << " m/s: p = " << p / 1e9 << " GPa, exact Hugoniot " << exact / 1e9 << " GPa");
    CHECK(p < exact);
    CHECK((exact - p) / exact < point.bound);
  }
}

TEST_CASE("sound speed rises under compression and never drops below c0", "[eos]") {
  CHECK(mieGruneisen(kAluminium, 1.2 * 2785, 0).sound_speed > 5328 * 1.1);
  CHECK(mieGruneisen(kAluminium, 0.8 * 2785, 0).sound_speed == Approx(5328));
}
