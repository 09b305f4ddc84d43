// SPDX-License-Identifier: MIT
#include "solver/metrics/stability_diagnostics.hpp"

#include <algorithm>
#include <cmath>

namespace crater {

StabilitySample sampleStability(const StabilityView& view, const std::vector<double>& reference_density) {
  StabilitySample sample;
  const std::size_t materials = reference_density.size();
  sample.density_ratio_min.assign(materials, std::numeric_limits<double>::infinity());
  sample.density_ratio_max.assign(materials, -std::numeric_limits<double>::infinity());
  double cross2 = std::numeric_limits<double>::infinity(), same2 = cross2;
  double* ratio_min = sample.density_ratio_min.data();
  double* ratio_max = sample.density_ratio_max.data();
  const std::int32_t* list = view.neighbours->neighbours();
  const long n = static_cast<long>(view.count);
#pragma omp parallel for schedule(static) reduction(min : cross2, same2) reduction(min : ratio_min[:materials]) \
    reduction(max : ratio_max[:materials])
  for (long i = 0; i < n; ++i) {
    const auto a = static_cast<std::size_t>(i);
    const Eigen::Vector2d xi = view.position[a];
    const std::int32_t body = view.body[a];
    double local_cross = std::numeric_limits<double>::infinity(), local_same = local_cross;
    for (std::int32_t k = view.neighbours->begin(a); k < view.neighbours->end(a); ++k) {
      const auto b = static_cast<std::size_t>(list[k]);
      const double r2 = (xi - view.position[b]).squaredNorm();
      if (view.body[b] == body) local_same = std::min(local_same, r2);
      else local_cross = std::min(local_cross, r2);
    }
    cross2 = std::min(cross2, local_cross);
    same2 = std::min(same2, local_same);
    const auto m = static_cast<std::size_t>(view.material[a]);
    const double ratio = view.density[a] / reference_density[m];
    ratio_min[m] = std::min(ratio_min[m], ratio);
    ratio_max[m] = std::max(ratio_max[m], ratio);
  }
  sample.min_cross_body_distance = std::sqrt(cross2);
  sample.min_same_body_distance = std::sqrt(same2);
  return sample;
}

double momentumMagnitudeSum(const double* mass, const Eigen::Vector2d* velocity, std::size_t count) {
  double sum = 0;  // serial: called once per run
  for (std::size_t i = 0; i < count; ++i) sum += mass[i] * velocity[i].norm();
  return sum;
}

void addSample(StabilityExtremes& extremes, const StabilitySample& sample, double time_s) {
  StabilitySample& worst = extremes.worst;
  if (extremes.samples == 0) {
    worst = sample;
    extremes.min_cross_body_time_s = extremes.min_same_body_time_s = time_s;
  } else {
    if (sample.min_cross_body_distance < worst.min_cross_body_distance) {
      worst.min_cross_body_distance = sample.min_cross_body_distance;
      extremes.min_cross_body_time_s = time_s;
    }
    if (sample.min_same_body_distance < worst.min_same_body_distance) {
      worst.min_same_body_distance = sample.min_same_body_distance;
      extremes.min_same_body_time_s = time_s;
    }
    for (std::size_t m = 0; m < worst.density_ratio_min.size(); ++m) {
      worst.density_ratio_min[m] = std::min(worst.density_ratio_min[m], sample.density_ratio_min[m]);
      worst.density_ratio_max[m] = std::max(worst.density_ratio_max[m], sample.density_ratio_max[m]);
    }
  }
  ++extremes.samples;
}

void addMomentum(StabilityExtremes& extremes, const Eigen::Vector2d& momentum) {
  if (extremes.momentum_scale > 0)
    extremes.momentum_error_rel =
        std::max(extremes.momentum_error_rel, (momentum - extremes.initial_momentum).norm() / extremes.momentum_scale);
}

namespace {
nlohmann::json finiteOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json stabilityJson(const StabilityExtremes& extremes, double spacing, const std::vector<std::string>& material_names,
                             double dt_initial, double dt_min, const std::string& sampled) {
  const StabilitySample& worst = extremes.worst;
  nlohmann::json density = nlohmann::json::object();
  for (std::size_t m = 0; m < material_names.size() && m < worst.density_ratio_min.size(); ++m)
    density[material_names[m]] = {{"min", finiteOrNull(worst.density_ratio_min[m])},
                                  {"max", finiteOrNull(worst.density_ratio_max[m])}};
  return {{"sampled", sampled},
          {"samples", extremes.samples},
          {"seconds", extremes.seconds},
          {"min_cross_body_distance_over_d", finiteOrNull(worst.min_cross_body_distance / spacing)},
          {"min_cross_body_distance_time_s", extremes.min_cross_body_time_s},
          {"min_same_body_distance_over_d", finiteOrNull(worst.min_same_body_distance / spacing)},
          {"min_same_body_distance_time_s", extremes.min_same_body_time_s},
          {"density_ratio", density},
          {"dt_min_over_dt_start", dt_initial > 0 ? finiteOrNull(dt_min / dt_initial) : nlohmann::json(nullptr)},
          {"momentum_error_rel_to_sum_mv", extremes.momentum_error_rel},
          {"momentum_scale_kg_m_s_per_m", extremes.momentum_scale}};
}

}  // namespace crater
