// SPDX-License-Identifier: MIT
#include "solver/metrics/impact_metrics.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "solver/neighbours/cell_list.hpp"

namespace crater {
namespace {

std::int32_t findRoot(std::vector<std::int32_t>& parent, std::int32_t i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

std::vector<Eigen::Vector2d> gather(const std::vector<Eigen::Vector2d>& values, const std::vector<std::size_t>& indices) {
  std::vector<Eigen::Vector2d> result;
  result.reserve(indices.size());
  for (auto i : indices) result.push_back(values[i]);
  return result;
}

}  // namespace

std::vector<std::int32_t> friendsOfFriends(const std::vector<Eigen::Vector2d>& points, double linking_length) {
  const std::size_t n = points.size();
  std::vector<std::int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const CellGrid grid = buildCellGrid(points.data(), n, linking_length);
  const double link2 = linking_length * linking_length;
  for (std::size_t i = 0; i < n; ++i)
    grid.forEachCandidate(points[i], [&](std::int32_t j) {
      if (static_cast<std::size_t>(j) <= i || (points[i] - points[static_cast<std::size_t>(j)]).squaredNorm() >= link2) return;
      const std::int32_t ri = findRoot(parent, static_cast<std::int32_t>(i)), rj = findRoot(parent, j);
      if (ri != rj) parent[static_cast<std::size_t>(std::max(ri, rj))] = std::min(ri, rj);
    });
  std::vector<std::int32_t> label(n, -1), root_label(n, -1);
  std::int32_t next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto root = static_cast<std::size_t>(findRoot(parent, static_cast<std::int32_t>(i)));
    if (root_label[root] < 0) root_label[root] = next++;
    label[i] = root_label[root];
  }
  return label;
}

ImpactMetrics measureImpact(const std::vector<Eigen::Vector2d>& position,
                            const std::vector<Eigen::Vector2d>& initial_position,
                            const std::vector<std::int32_t>& body, const ImpactGeometry& g) {
  ImpactMetrics metrics;
  const double link = 1.5 * g.spacing;
  std::vector<std::size_t> projectile, plate;
  for (std::size_t i = 0; i < body.size(); ++i) {
    if (body[i] == g.projectile_body) projectile.push_back(i);
    if (body[i] == g.target_body) plate.push_back(i);
  }

  if (!projectile.empty()) {
    const auto labels = friendsOfFriends(gather(position, projectile), link);
    std::vector<long> sizes(static_cast<std::size_t>(*std::max_element(labels.begin(), labels.end()) + 1), 0);
    for (auto l : labels) ++sizes[static_cast<std::size_t>(l)];
    const auto main = static_cast<std::int32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
    double lo = std::numeric_limits<double>::max(), hi = -lo, front = -lo;
    for (std::size_t k = 0; k < projectile.size(); ++k) {
      if (labels[k] != main) continue;
      const Eigen::Vector2d& p = position[projectile[k]];
      front = std::max(front, p.x());
      if (std::abs(p.y() - g.impact_y) > g.core_half_width) continue;
      lo = std::min(lo, p.x());
      hi = std::max(hi, p.x());
    }
    metrics.projectile_fragment_particles = sizes[static_cast<std::size_t>(main)];
    if (hi >= lo) metrics.longitudinal_diameter = hi - lo + g.spacing;
    if (g.plate_thickness > 0) metrics.penetration = front + 0.5 * g.spacing - g.plate_front_x;
  }

  if (!plate.empty() && g.plate_thickness > 0) {
    const auto labels = friendsOfFriends(gather(position, plate), link);
    std::vector<long> sizes(static_cast<std::size_t>(*std::max_element(labels.begin(), labels.end()) + 1), 0);
    for (auto l : labels) ++sizes[static_cast<std::size_t>(l)];
    const long min_size = std::max<long>(10, static_cast<long>(0.01 * static_cast<double>(plate.size())));
    double y_lo = -std::numeric_limits<double>::max(), y_hi = std::numeric_limits<double>::max();
    for (std::size_t k = 0; k < plate.size(); ++k) {
      const std::size_t i = plate[k];
      if (sizes[static_cast<std::size_t>(labels[k])] < min_size) {
        ++metrics.plate_debris_particles;
        continue;
      }
      if (std::abs(position[i].x() - initial_position[i].x()) >= 0.5 * g.plate_thickness) continue;
      const double y = position[i].y();
      if (y <= g.impact_y) y_lo = std::max(y_lo, y);
      else y_hi = std::min(y_hi, y);
    }
    if (y_lo > -std::numeric_limits<double>::max() && y_hi < std::numeric_limits<double>::max())
      metrics.crater_diameter = std::max(0.0, y_hi - y_lo - g.spacing);
  }
  return metrics;
}

}  // namespace crater
