// SPDX-License-Identifier: MIT
// The keys of run.json "metrics" that simulate() writes: what a campaign on the sph model may name.
#include "crater/simulate.hpp"

namespace crater {

const std::vector<std::string>& runMetricNames() {
  static const std::vector<std::string> names = {"crater_diameter_mm", "longitudinal_diameter_mm", "penetration_mm",
                                                  "projectile_fragment_particles", "plate_debris_particles"};
  return names;
}

}  // namespace crater
