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

// Upper physical bound of rho/rho0 for a body of `material` in a collision closing at
// `closing_speed`: the density behind a single shock whose particle-velocity jump is the whole
// closing speed, rho/rho0 = Us / (Us - up) with Us = c0 + s up (the linear Us-up Hugoniot the EOS is
// built on). Each body's actual jump is smaller (it shares the closing speed with the other body),
// so a larger value is numerical overshoot, not physics.
inline double hugoniotCompressionBound(const Material& material, double closing_speed) {
  const double us = material.bulk_sound_speed + material.hugoniot_slope * closing_speed;
  return us / (us - closing_speed);
}

}  // namespace crater::test
