// SPDX-License-Identifier: MIT
// resolution.lattice_offset: a sub-spacing shift of the lattice origin samples the same bodies
// with other particles (the noise floor of the indices rests on this).
#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

#include "crater/errors.hpp"
#include "crater/scene.hpp"
#include "crater/shape.hpp"

using namespace crater;

namespace {
const std::filesystem::path kScene = std::filesystem::path(CRATER_SOURCE_DIR) / "designs/scenes/sphere-plate.json";

std::set<std::pair<long, long>> cells(const LatticeFill& fill, double unit) {
  std::set<std::pair<long, long>> set;
  for (const auto& p : fill.positions) set.emplace(std::lround(p.x() / unit), std::lround(p.y() / unit));
  return set;
}

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}
}  // namespace

TEST_CASE("a shifted rectangle keeps its count, spacing and mass and stays inside", "[convergence][lattice]") {
  const double d = 0.25e-3;
  const Rectangle plate({0, -25e-3}, {2e-3, 25e-3});
  const LatticeFill base = plate.fill(d);
  for (const Eigen::Vector2d& offset : {Eigen::Vector2d(0.1e-3, 0.05e-3), Eigen::Vector2d(0.2e-3, 0.124e-3), Eigen::Vector2d(-0.07e-3, 0.3e-3)}) {
    CAPTURE(offset.transpose());
    const LatticeFill shifted = plate.fillShifted(d, offset);
    CHECK(shifted.positions.size() == base.positions.size());
    CHECK(sum(shifted.areas) == Approx(sum(base.areas)).epsilon(1e-12));
    CHECK(shifted.spacing == base.spacing);
    for (const auto& p : shifted.positions) REQUIRE(plate.contains(p));
    CHECK(cells(shifted, 1e-7) != cells(base, 1e-7));  // other particles
    CHECK(cells(shifted, 1e-7).size() == shifted.positions.size());  // no two on one spot
  }
  // A whole spacing is no shift at all.
  CHECK(cells(plate.fillShifted(d, {d, d}), 1e-7) == cells(base, 1e-7));
}

TEST_CASE("a shifted disc is carved from the moved lattice", "[convergence][lattice]") {
  const double d = 0.25e-3;
  const Disc disc({-5e-3, 0}, 5e-3);
  const LatticeFill base = disc.fill(d);
  CHECK(cells(disc.fillShifted(d, {0, 0}), 1e-7) == cells(base, 1e-7));  // zero offset: the same lattice
  const LatticeFill shifted = disc.fillShifted(d, {0.1e-3, 0.05e-3});
  for (const auto& p : shifted.positions) REQUIRE(disc.contains(p));
  // The carved area changes only along the boundary: by less than one cell per boundary cell.
  const double boundary_cells = 2 * 3.14159265 * 5e-3 / d;
  CHECK(std::abs(static_cast<double>(shifted.positions.size()) - static_cast<double>(base.positions.size())) < boundary_cells);
  CHECK(cells(shifted, 1e-7) != cells(base, 1e-7));
  // Interior particles sit exactly at the shifted lattice sites.
  for (const auto& p : shifted.positions) {
    const Eigen::Vector2d cell = (p - Eigen::Vector2d(-5e-3, 0) - Eigen::Vector2d(0.1e-3, 0.05e-3)) / d - Eigen::Vector2d(0.5, 0.5);
    REQUIRE(std::abs(cell.x() - std::round(cell.x())) < 1e-9);
    REQUIRE(std::abs(cell.y() - std::round(cell.y())) < 1e-9);
  }
}

TEST_CASE("the scene reads resolution.lattice_offset as a length vector", "[convergence][lattice][parsing]") {
  const Scene plain = loadScene(kScene);
  CHECK(plain.lattice_offset == Eigen::Vector2d(0, 0));
  nlohmann::json document = resolveSceneDocument(kScene);
  document["resolution"]["lattice_offset"] = {{"value", {0.02, 0.01}}, {"unit", "mm"}};
  const Scene shifted = parseScene(document, "scene.json");
  CHECK(shifted.lattice_offset.x() == Approx(2e-5));
  CHECK(shifted.lattice_offset.y() == Approx(1e-5));
  CHECK(shifted.hash != plain.hash);  // another lattice is another run

  document["resolution"]["lattice_offset"] = {{"value", {0.02, 0.01}}, {"unit", "s"}};
  CHECK_THROWS_AS(parseScene(document, "scene.json"), InputError);
  document["resolution"]["lattice_offset"] = {{"value", {0.02}}, {"unit", "mm"}};
  CHECK_THROWS_AS(parseScene(document, "scene.json"), InputError);
  document["resolution"]["lattice_offset"] = {{"value", {2000, 0}}, {"unit", "mm"}};
  try {
    parseScene(document, "scene.json");
    FAIL("a 2 m offset was accepted");
  } catch (const InputError& error) {
    CHECK(std::string(error.what()).find("/resolution/lattice_offset/value/0") != std::string::npos);
  }
}
