// SPDX-License-Identifier: MIT
// Cubic-spline kernel (Monaghan & Lattanzio 1985), 2-D normalisation 10 / (7 pi h^2), support 2h.
#pragma once
#include <numbers>

namespace crater {

struct CubicSpline {
  double h;
  double sigma;  // 10 / (7 pi h^2)

  explicit CubicSpline(double smoothing_length)
      : h(smoothing_length), sigma(10.0 / (7.0 * std::numbers::pi * smoothing_length * smoothing_length)) {}

  double support() const { return 2.0 * h; }

  // W and (dW/dr)/r together, for the pair loop: one s = r/h, one branch, one division.
  struct Pair {
    double value, derivative_over_r;
  };
  Pair pair(double r, double inverse_h) const {
    const double s = r * inverse_h;
    if (s < 1.0) {
      const double s2 = s * s;
      return {sigma * (1.0 - 1.5 * s2 + 0.75 * s2 * s), sigma * inverse_h * inverse_h * (-3.0 + 2.25 * s)};
    }
    const double t = 2.0 - s;
    return {sigma * 0.25 * t * t * t, -sigma * 0.75 * t * t * inverse_h / r};
  }

  // W(r, h): w(s) = 1 - 1.5 s^2 + 0.75 s^3 (s < 1), 0.25 (2 - s)^3 (1 <= s < 2), 0 beyond.
  double value(double r) const {
    const double s = r / h;
    if (s < 1.0) return sigma * (1.0 - 1.5 * s * s + 0.75 * s * s * s);
    if (s < 2.0) {
      const double t = 2.0 - s;
      return sigma * 0.25 * t * t * t;
    }
    return 0.0;
  }

  // dW/dr divided by r, so that grad_a W_ab = r_ab * derivativeOverR(|r_ab|).
  double derivativeOverR(double r) const {
    const double s = r / h;
    if (s < 1.0) return sigma / (h * h) * (-3.0 + 2.25 * s);
    if (s < 2.0) {
      const double t = 2.0 - s;
      return -sigma * 0.75 * t * t / (h * r);
    }
    return 0.0;
  }
};

}  // namespace crater
