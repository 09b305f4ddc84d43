// SPDX-License-Identifier: MIT
// FlushSubnormals: inside a run every thread flushes subnormal inputs and results to zero; after
// it, the threads' previous floating-point modes are back.
#include <catch2/catch.hpp>
#include <omp.h>

#include "solver/hydro/flush_subnormals.hpp"

using crater::FlushSubnormals;

namespace {
// Products that are subnormal in IEEE arithmetic: 1e-160^2 (a subnormal result) and 1e-310 * 1
// (a subnormal input). volatile keeps the compiler from folding them.
bool flushes() {
  volatile double small = 1e-160, tiny = 1e-310, one = 1.0;
  const double result_subnormal = small * small;
  const double input_subnormal = tiny * one;
  return result_subnormal == 0.0 && input_subnormal == 0.0;
}
}  // namespace

TEST_CASE("subnormals are flushed to zero in every thread of a run, and restored after", "[unit]") {
  if (!FlushSubnormals::supported()) {
    WARN("this build cannot flush subnormals (no SSE2): nothing to check");
    return;
  }
  REQUIRE_FALSE(flushes());  // IEEE default: 1e-320 and 1e-310 are representable
  constexpr int kThreads = 2;
  {
    const FlushSubnormals flush(kThreads);
    int flushing = 0;
#pragma omp parallel num_threads(kThreads) reduction(+ : flushing)
    flushing += flushes() ? 1 : 0;
    CHECK(flushing == kThreads);
  }
  int flushing = 0;
#pragma omp parallel num_threads(kThreads) reduction(+ : flushing)
  flushing += flushes() ? 1 : 0;
  CHECK(flushing == 0);
  CHECK_FALSE(flushes());
}
