// SPDX-License-Identifier: MIT
// The stability suite's cases at CI resolution, how to run one, and the bounds every case is held to.
#pragma once
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "crater/scene.hpp"
#include "crater/simulate.hpp"

namespace crater::test {

inline std::filesystem::path stabilityScene(const std::string& name) {
  return std::filesystem::path(CRATER_SOURCE_DIR) / "designs/stability" / (name + ".json");
}

inline Scene loadStabilityScene(const std::string& name, const std::vector<std::string>& set) {
  std::vector<Override> overrides;
  for (const auto& text : set) overrides.push_back(parseOverride(text));
  return loadScene(stabilityScene(name), overrides);
}

// Runs in-process on 2 threads, run.json only (no snapshots), quiet.
inline RunResult runStability(const Scene& scene, const std::string& tag) {
  RunOptions options;
  options.threads = 2;
  options.progress = false;
  options.write_snapshots = false;
  const auto out = std::filesystem::temp_directory_path() / ("crater-stability-" + tag);
  std::filesystem::remove_all(out);
  return simulate(scene, out, options);
}

// Single-shock estimate of rho/rho0 for a body of `material` in a collision closing at
// `closing_speed`: the density behind one shock whose particle-velocity jump is the whole closing
// speed, rho/rho0 = Us / (Us - up) with Us = c0 + s up. Each body's real jump is smaller, but
// curved and repeated shocks can compress further, so this is reported (a warning when exceeded),
// not asserted.
inline double hugoniotCompressionBound(const Material& material, double closing_speed) {
  const double us = material.bulk_sound_speed + material.hugoniot_slope * closing_speed;
  return us / (us - closing_speed);
}

// Hard ceiling of rho/rho0: the limiting compression of the linear Us-up Hugoniot, s / (s - 1)
// (Us / (Us - up) -> s / (s - 1) as up -> infinity). No shock of any strength compresses further.
inline double hugoniotLimitCompression(const Material& material) {
  return material.hugoniot_slope / (material.hugoniot_slope - 1.0);
}

}  // namespace crater::test
