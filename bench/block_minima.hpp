// SPDX-License-Identifier: MIT
// The stepping time of one benchmark case from R runs of a deterministic solver: step k is the same
// work in every run, so each stretch of steps can be timed by its least disturbed run.
#pragma once
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace crater::bench {

struct BlockMinima {
  double seconds = 0;  // sum over blocks of the block's fastest run
  long blocks = 0;
};

// Consecutive steps are grouped into blocks of at least block_s wall time (by the first run's
// step times; a single step longer than that is a block of its own). Each block's time is the
// fastest run's sum over it; the blocks' times are summed. Every run must hold the same steps.
inline BlockMinima blockMinima(const std::vector<std::vector<double>>& runs, double block_s) {
  BlockMinima result;
  if (runs.empty()) return result;
  const std::size_t steps = runs.front().size();
  for (std::size_t first = 0; first < steps;) {
    std::size_t last = first;
    double length = 0;
    while (last < steps && (last == first || length < block_s)) length += runs.front()[last++];
    double fastest = std::numeric_limits<double>::infinity();
    for (const auto& run : runs) {
      double seconds = 0;
      for (std::size_t k = first; k < last; ++k) seconds += run[k];
      fastest = std::min(fastest, seconds);
    }
    result.seconds += fastest;
    ++result.blocks;
    first = last;
  }
  return result;
}

}  // namespace crater::bench
