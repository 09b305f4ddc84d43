// SPDX-License-Identifier: MIT
// Mie-Grueneisen equation of state with a linear Us-up Hugoniot (physics.md section 3):
//   mu = rho/rho0 - 1; pH = a0 mu + b0 mu^2 + c0' mu^3 (mu > 0), a0 mu (mu <= 0);
//   a0 = rho0 c0^2, b0 = a0 (1 + 2(s-1)), c0' = a0 (2(s-1) + 3(s-1)^2);
//   p = (1 - Gamma0 mu / 2) pH + Gamma0 rho0 e.
#pragma once
#include <algorithm>
#include <cmath>

namespace crater {

struct MieGruneisenParameters {
  double reference_density;   // rho0, kg/m3
  double bulk_sound_speed;    // c0, m/s
  double hugoniot_slope;      // s
  double gruneisen_gamma;     // Gamma0
};

struct EosState {
  double pressure;     // Pa
  double sound_speed;  // m/s, bulk
};

inline EosState mieGruneisen(const MieGruneisenParameters& m, double density, double specific_energy) {
  const double rho0 = m.reference_density;
  const double mu = density / rho0 - 1.0;
  const double a0 = rho0 * m.bulk_sound_speed * m.bulk_sound_speed;
  const double sm1 = m.hugoniot_slope - 1.0;
  const double b0 = a0 * (1.0 + 2.0 * sm1);
  const double c0 = a0 * (2.0 * sm1 + 3.0 * sm1 * sm1);
  const double p_h = mu > 0 ? mu * (a0 + mu * (b0 + mu * c0)) : a0 * mu;
  const double dp_h_dmu = mu > 0 ? a0 + mu * (2.0 * b0 + 3.0 * mu * c0) : a0;
  const double g = m.gruneisen_gamma;
  const double pressure = (1.0 - 0.5 * g * mu) * p_h + g * rho0 * specific_energy;
  // c^2 = dp/drho|_e + (p / rho^2) dp/de, floored at c0^2 so that tension never gives a zero or
  // imaginary speed (the time step and the viscosity stay conservative).
  const double dp_drho = ((1.0 - 0.5 * g * mu) * dp_h_dmu - 0.5 * g * p_h) / rho0;
  const double c2 = dp_drho + pressure / (density * density) * g * rho0;
  const double c0_2 = m.bulk_sound_speed * m.bulk_sound_speed;
  return {pressure, std::sqrt(std::max(c2, c0_2))};
}

}  // namespace crater
