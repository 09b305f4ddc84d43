// SPDX-License-Identifier: MIT
#include "solver/neighbours/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crater {

CellGrid buildCellGrid(const Eigen::Vector2d* positions, std::size_t count, double min_cell_size) {
  CellGrid grid;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  for (std::size_t i = 0; i < count; ++i) {
    lo = lo.cwiseMin(positions[i]);
    hi = hi.cwiseMax(positions[i]);
  }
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
  for (std::size_t i = 0; i < count; ++i) {
    const int ix = std::min(grid.cellX(positions[i].x()), grid.nx - 1);
    const int iy = std::min(grid.cellY(positions[i].y()), grid.ny - 1);
    cell_of[i] = ix * grid.ny + iy;
    ++grid.cell_start[static_cast<std::size_t>(cell_of[i]) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) grid.cell_start[c + 1] += grid.cell_start[c];
  grid.particles.resize(count);
  std::vector<std::int32_t> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
  for (std::size_t i = 0; i < count; ++i) grid.particles[static_cast<std::size_t>(fill[cell_of[i]]++)] = static_cast<std::int32_t>(i);
  grid.sorted_x.resize(count);
  grid.sorted_y.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    grid.sorted_x[k] = positions[static_cast<std::size_t>(grid.particles[k])].x();
    grid.sorted_y[k] = positions[static_cast<std::size_t>(grid.particles[k])].y();
  }
  return grid;
}

}  // namespace crater
