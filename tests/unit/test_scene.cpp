// SPDX-License-Identifier: MIT
// Scene parsing: units, overrides, and the errors a user sees for bad scenes.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "crater/errors.hpp"
#include "crater/scene.hpp"
#include "crater/units.hpp"

using namespace crater;

namespace {
const std::filesystem::path kScene = std::filesystem::path(CRATER_SOURCE_DIR) / "designs/scenes/sphere-plate.json";

// Loads the shipped scene with overrides and returns the error message ("" when valid).
std::string errorOf(const std::vector<std::string>& overrides) {
  std::vector<Override> parsed;
  for (const auto& o : overrides) parsed.push_back(parseOverride(o));
  try {
    loadScene(kScene, parsed);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string errorOfDocument(const nlohmann::json& document) {
  try {
    parseScene(resolveSceneDocument(document, kScene.parent_path(), {}, "scene.json"), "scene.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json shipped() { return nlohmann::json::parse(std::ifstream(kScene)); }
}  // namespace

TEST_CASE("units convert to SI and reject the wrong dimension", "[parsing]") {
  CHECK(unitToSi("mm", Dimension::length) == 1e-3);
  CHECK(unitToSi("us", Dimension::time) == 1e-6);
  CHECK(unitToSi("km/s", Dimension::speed) == 1e3);
  CHECK(unitToSi("GPa", Dimension::pressure) == 1e9);
  CHECK(unitToSi("kg/m3", Dimension::density) == 1.0);
  CHECK_THROWS_WITH(unitToSi("mm", Dimension::speed), Catch::Contains("is a length, expected a speed"));
  CHECK_THROWS_WITH(unitToSi("furlong", Dimension::length), Catch::Contains("unknown unit"));
}

TEST_CASE("the shipped scene loads into SI", "[parsing]") {
  const Scene scene = loadScene(kScene);
  CHECK(scene.spacing == Approx(1e-4));
  CHECK(scene.h_over_d == 1.5);
  CHECK(scene.end_time == Approx(8e-6));
  REQUIRE(scene.bodies.size() == 2);
  CHECK(scene.bodies[0].name == "projectile");
  CHECK(scene.bodies[0].velocity.x() == Approx(3100));
  CHECK(scene.materials.size() == 1);  // both bodies are aluminium: inlined once
  CHECK(scene.materials[0].shear_modulus == Approx(28.6e9));
  CHECK(scene.effects.front().name == "mie_gruneisen");
  CHECK(scene.snapshot_times.back() == Approx(8e-6));
  CHECK(scene.document.contains("materials"));
  CHECK_FALSE(scene.document.contains("materials_file"));
}

TEST_CASE("overrides (--set) change numbers and material names before validation", "[parsing]") {
  const Scene scene = loadScene(kScene, {parseOverride("/bodies/0/velocity/value/0=1000"),
                                          parseOverride("/bodies/0/material=lead")});
  CHECK(scene.bodies[0].velocity.x() == Approx(1000));
  CHECK(scene.materials.size() == 2);
  CHECK(scene.materials[static_cast<std::size_t>(scene.bodies[0].material)].name == "lead");
  CHECK(scene.hash != loadScene(kScene).hash);
  CHECK(loadScene(kScene).hash == loadScene(kScene).hash);
}

TEST_CASE("a thickness that is no multiple of d is represented exactly", "[parsing]") {
  for (double thickness : {1.9, 2.0, 2.1}) {
    const Scene scene = loadScene(kScene, {parseOverride("/bodies/1/shape/max/value/0=" + std::to_string(thickness)),
                                            parseOverride("/resolution/spacing/value=0.4")});
    const auto fill = scene.bodies[1].shape->fill(scene.spacing);
    double area = 0;
    for (double a : fill.areas) area += a;
    CHECK(area == Approx(thickness * 1e-3 * 50e-3).epsilon(1e-12));
  }
}

TEST_CASE("bad scenes name file, JSON path and problem", "[parsing]") {
  CHECK_THAT(errorOf({"/resolution/spacing/value=0"}), Catch::Contains("/resolution/spacing") && Catch::Contains("must be positive"));
  CHECK_THAT(errorOf({"/resolution/spacing/value=-0.1"}), Catch::Contains("/resolution/spacing"));
  CHECK_THAT(errorOf({"/resolution/spacing/unit=\"m/s\""}), Catch::Contains("/resolution/spacing/unit") && Catch::Contains("expected a length"));
  CHECK_THAT(errorOf({"/bodies/0/material=unobtainium"}), Catch::Contains("/bodies/0/material") && Catch::Contains("unknown material"));
  CHECK_THAT(errorOf({"/bodies/0/shape/centre/value/0=-4"}), Catch::Contains("overlaps"));
  CHECK_THAT(errorOf({"/nothing/here=1"}), Catch::Contains("addresses nothing"));
  CHECK_THAT(errorOf({"/bodies/0/velocity/value/0=30000"}), Catch::Contains("20 km/s"));
  CHECK_THAT(errorOf({"/resolution/h_over_d=0.8"}), Catch::Contains("/resolution/h_over_d"));
  CHECK_THAT(errorOf({"/bodies/0/material=leed"}), Catch::Contains("did you mean 'lead'"));
  CHECK_THAT(errorOf({}), Catch::Equals(""));

  auto doc = shipped();
  doc["resolution"]["spcing"] = doc["resolution"]["spacing"];
  CHECK_THAT(errorOfDocument(doc), Catch::Contains("scene.json: /resolution/spcing: unknown key 'spcing' (did you mean 'spacing'?)"));
  doc = shipped();
  doc.erase("end_time");
  CHECK_THAT(errorOfDocument(doc), Catch::Contains("/end_time: missing required field"));
  doc = shipped();
  doc["effects"]["viscosity"] = nlohmann::json::object();
  CHECK_THAT(errorOfDocument(doc), Catch::Contains("/effects/viscosity: unknown effect"));
  doc = shipped();
  doc["effects"]["artificial_viscosity"]["alpah"] = 1;
  CHECK_THAT(errorOfDocument(doc), Catch::Contains("did you mean 'alpha'"));
  doc = shipped();
  doc["end_time"].erase("unit");
  CHECK_THAT(errorOfDocument(doc), Catch::Contains("/end_time/unit: missing unit"));
  doc = shipped();
  doc["effects"].erase("mie_gruneisen");
  CHECK_THAT(errorOfDocument(doc), Catch::Contains("equation of state is required"));
  doc = shipped();
  doc["bodies"][1]["shape"]["max"]["value"][1] = -26;
  CHECK_THAT(errorOfDocument(doc), Catch::Contains("/bodies/1/shape/max: max must exceed min"));
  doc = shipped();
  doc["bodies"][0]["shape"]["radius"]["value"] = 0.01;
  CHECK_THAT(errorOfDocument(doc), Catch::Contains("/bodies/0/shape: body has no particles"));
}
