// SPDX-License-Identifier: MIT
// Linked-cell grid over the particles' bounding box: particles sorted by cell (counting sort,
// stable in particle index, so the order never depends on the thread count).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace crater {

struct CellGrid {
  Eigen::Vector2d origin{0, 0};
  double cell_size = 0;
  int nx = 0, ny = 0;
  std::vector<std::int32_t> cell_start;  // nx*ny + 1 offsets into `particles`
  std::vector<std::int32_t> particles;   // particle indices, grouped by cell
  std::vector<double> sorted_x, sorted_y;  // their coordinates in the same order (contiguous scans)

  int cellX(double x) const { return static_cast<int>((x - origin.x()) / cell_size); }
  int cellY(double y) const { return static_cast<int>((y - origin.y()) / cell_size); }

  // Calls visit(j) for every particle in the 3x3 block of cells around `point`.
  template <class Visit>
  void forEachCandidate(const Eigen::Vector2d& point, Visit&& visit) const {
    const int cx = cellX(point.x()), cy = cellY(point.y());
    for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, nx - 1); ++ix)
      for (int iy = std::max(cy - 1, 0); iy <= std::min(cy + 1, ny - 1); ++iy) {
        const int cell = ix * ny + iy;
        for (std::int32_t k = cell_start[cell]; k < cell_start[cell + 1]; ++k) visit(particles[k]);
      }
  }
};

// Cells of at least `min_cell_size`; grown when the box is so sparse that cells would outnumber
// particles many times over (a debris cloud), which keeps memory O(N).
CellGrid buildCellGrid(const Eigen::Vector2d* positions, std::size_t count, double min_cell_size);

}  // namespace crater
