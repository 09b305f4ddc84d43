// SPDX-License-Identifier: MIT
#include "solver/neighbours/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crater {

CellGrid buildCellGrid(const Eigen::Vector2d* positions, std::size_t count, double min_cell_size) {
  CellGrid grid;
  // Bounding box, cell of each particle and the sorted coordinates in parallel (min/max and copies:
  // exact whatever the thread count); the counting sort's histogram and scatter stay serial, so
  // the order within a cell is the particle order.
  double lo_x = std::numeric_limits<double>::max(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
#pragma omp parallel for schedule(static) reduction(min : lo_x, lo_y) reduction(max : hi_x, hi_y)
  for (std::size_t i = 0; i < count; ++i) {
    lo_x = std::min(lo_x, positions[i].x());
    lo_y = std::min(lo_y, positions[i].y());
    hi_x = std::max(hi_x, positions[i].x());
    hi_y = std::max(hi_y, positions[i].y());
  }
  Eigen::Vector2d lo(lo_x, lo_y), hi(hi_x, hi_y);
  if (count == 0) lo = hi = Eigen::Vector2d::Zero();
  const Eigen::Vector2d extent = hi - lo;
  const double max_cells = 4.0 * static_cast<double>(count) + 1024.0;
  double cell = min_cell_size;
  while ((std::floor(extent.x() / cell) + 1) * (std::floor(extent.y() / cell) + 1) > max_cells) cell *= 1.5;
  grid.origin = lo;
  grid.cell_size = cell;
  grid.nx = static_cast<int>(std::floor(extent.x() / cell)) + 1;
  grid.ny = static_cast<int>(std::floor(extent.y() / cell)) + 1;
  const std::size_t cells = static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny);
  grid.cell_start.assign(cells + 1, 0);
  std::vector<std::int32_t> cell_of(count);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < count; ++i) {
    const int ix = std::min(grid.cellX(positions[i].x()), grid.nx - 1);
    const int iy = std::min(grid.cellY(positions[i].y()), grid.ny - 1);
    cell_of[i] = ix * grid.ny + iy;
  }
  for (std::size_t i = 0; i < count; ++i) ++grid.cell_start[static_cast<std::size_t>(cell_of[i]) + 1];
  for (std::size_t c = 0; c < cells; ++c) grid.cell_start[c + 1] += grid.cell_start[c];
  grid.particles.resize(count);
  std::vector<std::int32_t> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
  for (std::size_t i = 0; i < count; ++i) grid.particles[static_cast<std::size_t>(fill[cell_of[i]]++)] = static_cast<std::int32_t>(i);
  grid.sorted_x.resize(count);
  grid.sorted_y.resize(count);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < count; ++k) {
    grid.sorted_x[k] = positions[static_cast<std::size_t>(grid.particles[k])].x();
    grid.sorted_y[k] = positions[static_cast<std::size_t>(grid.particles[k])].y();
  }
  return grid;
}

}  // namespace crater
