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
      used_.assign(threads, 0);
      block_begin.resize(threads + 1);
      for (std::size_t t = 0; t <= threads; ++t) block_begin[t] = n * t / threads;
    }
    // A thread-local vector (swapped in and out): push_back on vectors that sit side by side in
    // buffers_ would share one cache line between the threads. Its size is the capacity; `used`
    // counts the entries, so slots can be written before they are known to be kept.
    std::vector<std::int32_t> buffer;
    buffer.swap(buffers_[thread]);
    std::size_t used = 0;
    for (std::size_t i = block_begin[thread]; i < block_begin[thread + 1]; ++i) {
      const std::size_t before = used;
      const double xi = positions[i].x(), yi = positions[i].y();
      const auto self = static_cast<std::int32_t>(i);
      const int cx = grid.cellX(xi), cy = grid.cellY(yi);
      // The 3 x 3 block as three runs of cells that are contiguous in cell order (cell = ix * ny +
      // iy), visited in the same order as CellGrid::forEachCandidate; each run is a contiguous
      // slice of the cell-sorted coordinates, tested without a branch.
      for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, grid.nx - 1); ++ix) {
        const std::int32_t first = grid.cell_start[static_cast<std::size_t>(ix * grid.ny + std::max(cy - 1, 0))];
        const std::int32_t last = grid.cell_start[static_cast<std::size_t>(ix * grid.ny + std::min(cy + 1, grid.ny - 1) + 1)];
        if (last <= first) continue;
        if (used + static_cast<std::size_t>(last - first) > buffer.size())
          buffer.resize(std::max<std::size_t>(2 * buffer.size(), used + static_cast<std::size_t>(last - first) + 1024));
        std::int32_t* out = buffer.data() + used;
        std::size_t kept = 0;
        for (std::int32_t k = first; k < last; ++k) {
          const double dx = xi - grid.sorted_x[static_cast<std::size_t>(k)];
          const double dy = yi - grid.sorted_y[static_cast<std::size_t>(k)];
          const std::int32_t j = grid.particles[static_cast<std::size_t>(k)];
          out[kept] = j;
          kept += (dx * dx + dy * dy < radius2) & (j != self) ? 1 : 0;
        }
        used += kept;
      }
      offsets_[i + 1] = static_cast<std::int32_t>(used - before);
    }
    used_[thread] = used;
    buffers_[thread].swap(buffer);
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  neighbours_.resize(static_cast<std::size_t>(offsets_[n]));
  for (std::size_t t = 0; t + 1 < block_begin.size(); ++t)
    std::copy_n(buffers_[t].begin(), used_[t], neighbours_.begin() + offsets_[block_begin[t]]);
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
