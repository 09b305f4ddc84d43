// SPDX-License-Identifier: MIT
#include "solver/neighbours/verlet_list.hpp"

#include <algorithm>

#include "solver/neighbours/cell_list.hpp"

namespace crater {

void VerletList::build(const std::vector<Eigen::Vector2d>& positions) {
  const std::size_t n = positions.size();
  const double radius = cutoff_ + skin_;
  const double radius2 = radius * radius;
  const CellGrid grid = buildCellGrid(positions.data(), n, radius);
  offsets_.assign(n + 1, 0);
  // Two passes (count, then fill) keep the CSR layout and the neighbour order thread-independent.
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t count = 0;
    const Eigen::Vector2d& xi = positions[i];
    grid.forEachCandidate(xi, [&](std::int32_t j) {
      if (static_cast<std::size_t>(j) != i && (xi - positions[static_cast<std::size_t>(j)]).squaredNorm() < radius2) ++count;
    });
    offsets_[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  neighbours_.resize(static_cast<std::size_t>(offsets_[n]));
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t slot = offsets_[i];
    const Eigen::Vector2d& xi = positions[i];
    grid.forEachCandidate(xi, [&](std::int32_t j) {
      if (static_cast<std::size_t>(j) != i && (xi - positions[static_cast<std::size_t>(j)]).squaredNorm() < radius2)
        neighbours_[static_cast<std::size_t>(slot++)] = j;
    });
  }
  reference_ = positions;
  ++builds_;
}

bool VerletList::needsRebuild(const std::vector<Eigen::Vector2d>& positions) const {
  if (reference_.size() != positions.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  double max_moved2 = 0;
  const std::size_t n = positions.size();
#pragma omp parallel for reduction(max : max_moved2) schedule(static)
  for (std::size_t i = 0; i < n; ++i) max_moved2 = std::max(max_moved2, (positions[i] - reference_[i]).squaredNorm());
  return max_moved2 > limit2;
}

bool VerletList::update(const std::vector<Eigen::Vector2d>& positions) {
  if (!needsRebuild(positions)) return false;
  build(positions);
  return true;
}

std::vector<std::vector<std::int32_t>> bruteForceNeighbours(const std::vector<Eigen::Vector2d>& positions, double radius) {
  std::vector<std::vector<std::int32_t>> result(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (std::size_t j = 0; j < positions.size(); ++j)
      if (i != j && (positions[i] - positions[j]).norm() < radius) result[i].push_back(static_cast<std::int32_t>(j));
  return result;
}

}  // namespace crater
