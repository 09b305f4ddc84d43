// SPDX-License-Identifier: MIT
// The three outputs of a run, defined precisely (README "Metrics"). x is the impact axis (plate
// normal), y runs along the plate. Debris is excluded by friends-of-friends clustering with a
// linking length of 1.5 d.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace crater {

struct ImpactGeometry {
  int projectile_body = 0;      // the scene's first body
  int target_body = 1;          // the scene's second body (the plate)
  double spacing = 0;           // d, m
  double impact_y = 0;          // lateral position of the impact axis (projectile centre), m
  double core_half_width = 0;   // half-width of the band around the axis for the longitudinal diameter, m
  double plate_front_x = 0;     // the plate's initial front face, m
  double plate_thickness = 0;   // initial plate thickness W, m
};

struct ImpactMetrics {
  std::optional<double> crater_diameter;        // m
  std::optional<double> longitudinal_diameter;  // m
  std::optional<double> penetration;            // m
  long projectile_fragment_particles = 0;       // particles in the projectile's largest cluster
  long plate_debris_particles = 0;              // plate particles in clusters below the size cut
};

// Friends-of-friends cluster label (0..k-1, in order of each cluster's smallest index) of every
// point; points closer than `linking_length` share a cluster.
std::vector<std::int32_t> friendsOfFriends(const std::vector<Eigen::Vector2d>& points, double linking_length);

// Longitudinal diameter: extent along x, max x - min x + d, of the particles of the projectile's
// largest cluster that lie within core_half_width (a quarter of the projectile's initial width)
// of the impact axis: the thickness of the flattened projectile on its axis, not of material
// smeared along the crater walls.
// Penetration: the largest x of that cluster + d/2, measured from the plate's initial front face.
// Crater diameter: the plate particles that count are those in clusters of at least
// max(10, 1 % of the plate) particles (smaller clusters are debris); of those, a particle is
// intact when it has moved less than W/2 along x from where it started. The crater is the gap
// between the intact particles closest to the impact axis on either side: y_hi - y_lo - d,
// which is 0 for an untouched plate and w for a clean hole of width w.
ImpactMetrics measureImpact(const std::vector<Eigen::Vector2d>& position,
                            const std::vector<Eigen::Vector2d>& initial_position,
                            const std::vector<std::int32_t>& body, const ImpactGeometry& geometry);

}  // namespace crater
