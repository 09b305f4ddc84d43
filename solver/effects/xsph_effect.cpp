// SPDX-License-Identifier: MIT
// Effect `xsph` (Monaghan 1989): particles move with v_a + eps sum_b (m_b / rhobar_ab) (v_b - v_a) W_ab.
// The pair kernel accumulates the sum; the drift adds eps times it.
#include "crater/json_reader.hpp"
#include "solver/effects/core_fields.hpp"
#include "solver/effects/registry.hpp"

namespace crater::effects {
namespace {

class XsphEffect final : public Effect {
 public:
  explicit XsphEffect(double epsilon) : epsilon_(epsilon) {}
  std::string name() const override { return "xsph"; }
  std::vector<FieldSpec> fields() const override { return {{fields::xsph_velocity, FieldType::vector, "m/s"}}; }
  void configurePairs(PairSettings& settings) const override {
    settings.xsph = true;
    settings.xsph_epsilon = epsilon_;
  }

 private:
  double epsilon_;
};

}  // namespace

std::unique_ptr<Effect> makeXsph(const Scene& scene, const nlohmann::json& parameters, const std::string& path) {
  ObjectReader reader(parameters, scene.file, path);
  const double epsilon = reader.number("epsilon", 0.5);
  requireRange(epsilon, 0, 1, scene.file, path + "/epsilon", true);
  reader.finish();
  return std::make_unique<XsphEffect>(epsilon);
}

}  // namespace crater::effects
