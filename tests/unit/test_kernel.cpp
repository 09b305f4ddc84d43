// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "solver/kernel/cubic_spline.hpp"

using crater::CubicSpline;

TEST_CASE("cubic spline integrates to one in 2-D", "[kernel]") {
  const CubicSpline kernel(0.15e-3);
  // Polar quadrature: integral W 2 pi r dr over [0, 2h].
  const int n = 20000;
  const double dr = kernel.support() / n;
  double integral = 0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    integral += kernel.value(r) * 2.0 * std::numbers::pi * r * dr;
  }
  CHECK(integral == Approx(1.0).epsilon(1e-6));
  CHECK(kernel.value(kernel.support()) == 0.0);
  CHECK(kernel.value(0.0) == Approx(10.0 / (7.0 * std::numbers::pi * kernel.h * kernel.h)));
}

TEST_CASE("kernel gradient matches the derivative of the kernel", "[kernel]") {
  const CubicSpline kernel(1.0);
  for (double r : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9}) {
    const double step = 1e-6;
    const double numeric = (kernel.value(r + step) - kernel.value(r - step)) / (2 * step);
    CHECK(kernel.derivativeOverR(r) * r == Approx(numeric).epsilon(1e-6));
    CHECK(kernel.derivativeOverR(r) < 0);  // W decreases outward: gradient points to the neighbour
  }
}

TEST_CASE("lattice sums: partition of unity and gradient consistency", "[kernel]") {
  // On a square lattice with h/d = 1.5: sum V W ~ 1, sum V grad W ~ 0, sum V (x_b - x_a) (x) grad_a W ~ I (the gradient of x is 1).
  const double d = 1.0;
  const CubicSpline kernel(1.5 * d);
  double sum_w = 0, gx = 0, gy = 0, mxx = 0, mxy = 0, myy = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const double x = i * d, y = j * d, r = std::hypot(x, y);  // x_a - x_b = -(x, y)
      sum_w += d * d * kernel.value(r);
      if (r == 0) continue;
      const double f = kernel.derivativeOverR(r);
      const double grad_x = -x * f, grad_y = -y * f;  // grad_a W_ab with r_ab = -(x, y)
      gx += d * d * grad_x;
      gy += d * d * grad_y;
      mxx += d * d * x * grad_x;
      mxy += d * d * x * grad_y;
      myy += d * d * y * grad_y;
    }
  CHECK(sum_w == Approx(1.0).epsilon(0.01));
  CHECK(std::abs(gx) < 1e-12);
  CHECK(std::abs(gy) < 1e-12);
  CHECK(mxx == Approx(1.0).epsilon(0.01));
  CHECK(myy == Approx(1.0).epsilon(0.01));
  CHECK(std::abs(mxy) < 1e-12);
}

TEST_CASE("the pair loop's fused kernel evaluation equals W and (dW/dr)/r", "[kernel]") {
  const CubicSpline kernel(0.15e-3);
  const double inverse_h = 1.0 / kernel.h;
  for (double s : {0.05, 0.5, 0.999, 1.0, 1.001, 1.5, 1.999}) {
    const double r = s * kernel.h;
    const CubicSpline::Pair pair = kernel.pair(r, inverse_h);
    CHECK(pair.value == Approx(kernel.value(r)).epsilon(1e-13));
    CHECK(pair.derivative_over_r == Approx(kernel.derivativeOverR(r)).epsilon(1e-13));
  }
}
