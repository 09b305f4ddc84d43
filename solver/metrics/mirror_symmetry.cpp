// SPDX-License-Identifier: MIT
#include "solver/metrics/mirror_symmetry.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace crater {

std::optional<double> mirrorMismatch(const std::vector<Eigen::Vector2d>& position,
                                     const std::vector<Eigen::Vector2d>& initial_position, double y_axis,
                                     double spacing) {
  // Lattice positions are exact to rounding: a key on a grid of 1e-6 d matches mirror partners.
  const double resolution = 1e-6 * spacing;
  const auto key = [&](double x, double y) { return std::make_pair(std::llround(x / resolution), std::llround(y / resolution)); };
  std::map<std::pair<long long, long long>, std::size_t> by_start;
  for (std::size_t i = 0; i < initial_position.size(); ++i)
    by_start.emplace(key(initial_position[i].x(), initial_position[i].y() - y_axis), i);
  double worst = 0;
  for (std::size_t i = 0; i < initial_position.size(); ++i) {
    const auto partner = by_start.find(key(initial_position[i].x(), y_axis - initial_position[i].y()));
    if (partner == by_start.end()) return std::nullopt;
    const Eigen::Vector2d& a = position[i];
    const Eigen::Vector2d& b = position[partner->second];
    worst = std::max(worst, std::hypot(a.x() - b.x(), a.y() + b.y() - 2.0 * y_axis));
  }
  return worst / spacing;
}

}  // namespace crater
