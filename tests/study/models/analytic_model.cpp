// SPDX-License-Identifier: MIT
// An analytic `command` model for the study tests: reads params.json, writes results.json with
//   q = c V^a W^b   (elasticities close to a and b; PC = a^2 / (a^2 + b^2) for equal relative steps)
//   linear = 3 V + 2 W,   zero = 0   (EI undefined: Q0 = 0)
// V and W come from document/inputs, c, a, b and the failure switches from document/model.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

int main() {
  std::ifstream in("params.json");
  if (!in) {
    std::cerr << "analytic_model: no params.json in the working directory\n";
    return 2;
  }
  const nlohmann::json params = nlohmann::json::parse(in);
  const nlohmann::json& document = params.at("document");
  const double v = document.at("inputs").at("V").get<double>();
  const double w = document.at("inputs").at("W").get<double>();
  const nlohmann::json model = document.value("model", nlohmann::json::object());
  const double c = model.value("c", 1.0), a = model.value("a", 1.0), b = model.value("b", 1.0);

  if (const int sleep_ms = model.value("sleep_ms", 0); sleep_ms > 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms));
  if (model.contains("fail_above_V") && v > model["fail_above_V"].get<double>()) {
    std::cerr << "analytic_model: V = " << v << " is above fail_above_V: failing on purpose\n";
    return 1;
  }
  std::ofstream out("results.json");
  if (model.contains("garbage_above_V") && v > model["garbage_above_V"].get<double>()) {
    out << "{\"metrics\": {\"q\": ";  // truncated on purpose
    return 0;
  }
  const nlohmann::json results = {{"metrics", {{"q", c * std::pow(v, a) * std::pow(w, b)}, {"linear", 3 * v + 2 * w}, {"zero", 0.0}}}};
  out << results.dump(2) << "\n";
  std::cout << "analytic_model: V = " << v << ", W = " << w << "\n";
  return 0;
}
