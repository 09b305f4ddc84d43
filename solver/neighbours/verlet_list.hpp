// SPDX-License-Identifier: MIT
// Verlet neighbour list (CSR) with a skin: built from the cell grid with radius cutoff + skin and
// reused until some particle has moved more than skin / 2 since the build.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace crater {

class VerletList {
 public:
  VerletList(double cutoff, double skin) : cutoff_(cutoff), skin_(skin) {}

  void build(const std::vector<Eigen::Vector2d>& positions);
  bool needsRebuild(const std::vector<Eigen::Vector2d>& positions) const;
  // Rebuilds when needed; returns whether it did.
  bool update(const std::vector<Eigen::Vector2d>& positions);

  std::int32_t begin(std::size_t i) const { return offsets_[i]; }
  std::int32_t end(std::size_t i) const { return offsets_[i + 1]; }
  const std::int32_t* neighbours() const { return neighbours_.data(); }
  std::size_t pairCount() const { return neighbours_.size(); }
  long builds() const { return builds_; }
  double cutoff() const { return cutoff_; }
  std::size_t bytes() const { return (offsets_.capacity() + neighbours_.capacity()) * sizeof(std::int32_t) + reference_.capacity() * sizeof(Eigen::Vector2d); }

 private:
  double cutoff_, skin_;
  std::vector<std::int32_t> offsets_{0};
  std::vector<std::int32_t> neighbours_;
  std::vector<Eigen::Vector2d> reference_;  // positions at the last build
  std::vector<std::vector<std::int32_t>> buffers_;  // one per thread, kept between builds (size = capacity)
  std::vector<std::size_t> used_;                   // entries of each buffer filled by the last build
  long builds_ = 0;
};

// O(N^2) reference: sorted neighbour indices within `radius` (excluding self), for the oracle test.
std::vector<std::vector<std::int32_t>> bruteForceNeighbours(const std::vector<Eigen::Vector2d>& positions, double radius);

}  // namespace crater
