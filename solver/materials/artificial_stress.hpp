// SPDX-License-Identifier: MIT
// Gray, Monaghan & Swift (2001) artificial stress tensor of one particle: for each tensile
// principal value sigma_i of the in-plane Cauchy stress, R_i = -eps sigma_i / rho^2 (0 if
// compressive), rotated back to x, y. Symmetric tensors as (xx, yy, xy).
#pragma once
#include <Eigen/Core>
#include <cmath>

namespace crater {

inline Eigen::Vector3d artificialStressTensor(const Eigen::Vector3d& sigma, double density, double epsilon) {
  const double mean = 0.5 * (sigma[0] + sigma[1]);
  const double half_diff = 0.5 * (sigma[0] - sigma[1]);
  const double radius = std::sqrt(half_diff * half_diff + sigma[2] * sigma[2]);
  const double s1 = mean + radius, s2 = mean - radius;
  const double theta = 0.5 * std::atan2(sigma[2], half_diff);  // principal direction of s1
  const double c = std::cos(theta), s = std::sin(theta);
  const double scale = -epsilon / (density * density);
  const double r1 = s1 > 0 ? scale * s1 : 0.0;
  const double r2 = s2 > 0 ? scale * s2 : 0.0;
  return {r1 * c * c + r2 * s * s, r1 * s * s + r2 * c * c, (r1 - r2) * s * c};
}

}  // namespace crater
