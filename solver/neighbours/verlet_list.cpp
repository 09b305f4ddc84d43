// SPDX-License-Identifier: MIT
#include "solver/neighbours/verlet_list.hpp"

#include <omp.h>

#include <algorithm>

#include "solver/neighbours/cell_list.hpp"

namespace crater {

void VerletList::build(const std::vector<Eigen::Vector2d>& positions) {
  const std::size_t n = positions.size();
  const double radius = cutoff_ + skin_;
  const double radius2 = radius * radius;
  const CellGrid grid = buildCellGrid(positions.data(), n, radius);
  offsets_.assign(n + 1, 0);
  // One pass: each thread fills its own buffer for a contiguous block of particles; the blocks
  // are then concatenated in order, so the CSR layout never depends on the thread count.
  std::vector<std::size_t> block_begin;
#pragma omp parallel
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
    {
      buffers_.resize(threads);
      block_begin.resize(threads + 1);
      for (std::size_t t = 0; t <= threads; ++t) block_begin[t] = n * t / threads;
    }
    // A thread-local vector (swapped in and out): push_back on vectors that sit side by side in
    // buffers_ would share one cache line between the threads.
    std::vector<std::int32_t> buffer;
    buffer.swap(buffers_[thread]);
    buffer.clear();
    for (std::size_t i = block_begin[thread]; i < block_begin[thread + 1]; ++i) {
      const std::size_t before = buffer.size();
      const Eigen::Vector2d& xi = positions[i];
      grid.forEachCandidate(xi, [&](std::int32_t j) {
        if (static_cast<std::size_t>(j) != i && (xi - positions[static_cast<std::size_t>(j)]).squaredNorm() < radius2)
          buffer.push_back(j);
      });
      offsets_[i + 1] = static_cast<std::int32_t>(buffer.size() - before);
    }
    buffers_[thread].swap(buffer);
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  neighbours_.resize(static_cast<std::size_t>(offsets_[n]));
  for (std::size_t t = 0; t + 1 < block_begin.size(); ++t)
    std::copy(buffers_[t].begin(), buffers_[t].end(), neighbours_.begin() + offsets_[block_begin[t]]);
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
