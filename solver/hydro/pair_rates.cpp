// SPDX-License-Identifier: MIT
#include "solver/hydro/pair_rates.hpp"

#include <array>
#include <cmath>
#include <utility>

namespace crater {
namespace {

// One instantiation per combination of pair terms: the flags are compile-time, so a term that is
// off costs nothing in the loop.
template <bool kGradient, bool kViscosity, bool kArtificialStress, bool kXsph>
long pairLoop(const PairView& view, const CubicSpline& kernel, const PairSettings& settings, std::size_t begin,
              std::size_t end) {
  const double h = kernel.h;
  const double support2 = kernel.support() * kernel.support();
  const double eta2h2 = settings.eta2 * h * h;
  const double inverse_w_d = kArtificialStress ? 1.0 / kernel.value(settings.spacing) : 0.0;
  const std::int32_t* neighbour = view.neighbours->neighbours();
  const double min_r2 = 1e-12 * h * h;
  const double inverse_h = 1.0 / h;  // two particles on one spot: no division by zero
  long pairs = 0;
#pragma omp parallel for schedule(dynamic, 128) reduction(+ : pairs)
  for (std::size_t a = begin; a < end; ++a) {
    const Vec2 xa = view.position[a];
    const Vec2 va = view.velocity[a];
    const Vec3 ta = view.stress_over_density2[a];
    const double rho_a = view.density[a];
    const double c_a = view.sound_speed[a];
    Vec3 ra = Vec3::Zero();
    if constexpr (kArtificialStress) ra = view.artificial_stress[a];
    double ax = 0, ay = 0, drho = 0, de = 0;
    double lxx = 0, lxy = 0, lyx = 0, lyy = 0, sx = 0, sy = 0;
    for (std::int32_t k = view.neighbours->begin(a); k < view.neighbours->end(a); ++k) {
      const auto b = static_cast<std::size_t>(neighbour[k]);
      const double dx = xa.x() - view.position[b].x();
      const double dy = xa.y() - view.position[b].y();
      const double r2 = dx * dx + dy * dy;
      if (r2 >= support2) continue;  // a Verlet-skin candidate (well predicted: cheaper than computing it)
      ++pairs;
      const double r = std::sqrt(std::max(r2, min_r2));
      const CubicSpline::Pair w_ab = kernel.pair(r, inverse_h);
      const double gx = w_ab.derivative_over_r * dx, gy = w_ab.derivative_over_r * dy;  // grad_a W_ab
      const double dvx = va.x() - view.velocity[b].x();
      const double dvy = va.y() - view.velocity[b].y();
      const double m_b = view.mass[b];
      const double rho_b = view.density[b];
      const double inverse_rhobar = 2.0 / (rho_a + rho_b);
      // Continuity: d rho_a / dt = sum_b m_b v_ab . grad_a W_ab.
      drho += m_b * (dvx * gx + dvy * gy);
      // Momentum bracket T_ab = sigma_a / rho_a^2 + sigma_b / rho_b^2 - Pi_ab I [+ (R_a + R_b) f^n].
      const Vec3& tb = view.stress_over_density2[b];
      double txx = ta[0] + tb[0], tyy = ta[1] + tb[1], txy = ta[2] + tb[2];
      if constexpr (kViscosity) {
        // Only approaching pairs (v_ab . r_ab < 0) feel it: mu = 0 otherwise, so Pi = 0, without a branch.
        const double vr = std::min(dvx * dx + dvy * dy, 0.0);
        const double mu = h * vr / (r2 + eta2h2);
        const double cbar = 0.5 * (c_a + view.sound_speed[b]);
        const double pi_ab = (-settings.alpha * cbar * mu + settings.beta * mu * mu) * inverse_rhobar;
        txx -= pi_ab;
        tyy -= pi_ab;
      }
      const double w = w_ab.value;
      if constexpr (kArtificialStress) {
        const double ratio = w * inverse_w_d;
        double fn = ratio;
        for (int p = 1; p < settings.artificial_stress_n; ++p) fn *= ratio;
        const Vec3& rb = view.artificial_stress[b];
        txx += fn * (ra[0] + rb[0]);
        tyy += fn * (ra[1] + rb[1]);
        txy += fn * (ra[2] + rb[2]);
      }
      // Momentum: dv_a/dt = sum_b m_b T_ab . grad_a W_ab.
      const double fx = txx * gx + txy * gy;
      const double fy = txy * gx + tyy * gy;
      ax += m_b * fx;
      ay += m_b * fy;
      // Energy, the form that conserves sum m (v^2/2 + e) exactly with the momentum equation:
      // de_a/dt = -1/2 sum_b m_b v_ab . (T_ab . grad_a W_ab) (= the pressure and viscous terms of
      // physics.md plus the deviatoric work written pairwise).
      de -= 0.5 * m_b * (dvx * fx + dvy * fy);
      if constexpr (kGradient) {
        // (grad v)_a = sum_b (m_b / rho_b) (v_b - v_a) (x) grad_a W_ab.
        const double volume = m_b / rho_b;
        lxx -= volume * dvx * gx;
        lxy -= volume * dvx * gy;
        lyx -= volume * dvy * gx;
        lyy -= volume * dvy * gy;
      }
      if constexpr (kXsph) {
        const double weight = m_b * w * inverse_rhobar;
        sx -= weight * dvx;
        sy -= weight * dvy;
      }
    }
    view.acceleration[a] = {ax, ay};
    view.density_rate[a] = drho;
    view.energy_rate[a] = de;
    if constexpr (kGradient) view.velocity_gradient[a] << lxx, lxy, lyx, lyy;
    if constexpr (kXsph) view.xsph_velocity[a] = {settings.xsph_epsilon * sx, settings.xsph_epsilon * sy};
  }
  return pairs;
}

using Loop = long (*)(const PairView&, const CubicSpline&, const PairSettings&, std::size_t, std::size_t);

template <int kMask>
constexpr Loop loopFor() {
  return &pairLoop<(kMask & 1) != 0, (kMask & 2) != 0, (kMask & 4) != 0, (kMask & 8) != 0>;
}

template <int... kMasks>
constexpr auto makeTable(std::integer_sequence<int, kMasks...>) {
  return std::array<Loop, sizeof...(kMasks)>{loopFor<kMasks>()...};
}

}  // namespace

long computePairRates(const PairView& view, const CubicSpline& kernel, const PairSettings& settings,
                      std::size_t begin, std::size_t end) {
  static constexpr auto kTable = makeTable(std::make_integer_sequence<int, 16>{});
  const int mask = (settings.velocity_gradient ? 1 : 0) | (settings.viscosity ? 2 : 0) |
                   (settings.artificial_stress ? 4 : 0) | (settings.xsph ? 8 : 0);
  return kTable[static_cast<std::size_t>(mask)](view, kernel, settings, begin, end);
}

}  // namespace crater
