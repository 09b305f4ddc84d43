// SPDX-License-Identifier: MIT
// Sums whose result does not depend on the thread count: fixed blocks summed in parallel, then
// the block sums added in order.
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace crater {

template <std::size_t K, class Term>
std::array<double, K> deterministicSum(std::size_t count, Term&& term) {
  constexpr std::size_t kBlock = 2048;
  const std::size_t blocks = (count + kBlock - 1) / kBlock;
  std::vector<std::array<double, K>> partial(blocks);
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    std::array<double, K> sum{};
    const std::size_t end = std::min(count, (b + 1) * kBlock);
    for (std::size_t i = b * kBlock; i < end; ++i) {
      const std::array<double, K> value = term(i);
      for (std::size_t k = 0; k < K; ++k) sum[k] += value[k];
    }
    partial[b] = sum;
  }
  std::array<double, K> total{};
  for (const auto& sum : partial)
    for (std::size_t k = 0; k < K; ++k) total[k] += sum[k];
  return total;
}

}  // namespace crater
