// SPDX-License-Identifier: MIT
// How far a run has drifted from mirror symmetry about the impact axis y = y_axis.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace crater {

// Pairs each particle with the one that started at its mirror image (x0, 2 y_axis - y0) and returns
// the largest |(x_a - x_b, y_a + y_b - 2 y_axis)| over the pairs, in units of `spacing`. Empty when
// the initial configuration is not mirror-symmetric (some particle has no partner).
std::optional<double> mirrorMismatch(const std::vector<Eigen::Vector2d>& position,
                                     const std::vector<Eigen::Vector2d>& initial_position, double y_axis,
                                     double spacing);

}  // namespace crater
