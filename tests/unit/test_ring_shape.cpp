// SPDX-License-Identifier: MIT
// The ring (annulus) shape: its lattice fill and its JSON parsing.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <set>

#include "crater/errors.hpp"
#include "crater/shape.hpp"

using namespace crater;

namespace {
nlohmann::json ringJson(double inner_mm, double outer_mm) {
  return {{"type", "ring"},
          {"centre", {{"value", {1.0, -2.0}}, {"unit", "mm"}}},
          {"inner_radius", {{"value", inner_mm}, {"unit", "mm"}}},
          {"outer_radius", {{"value", outer_mm}, {"unit", "mm"}}}};
}
}  // namespace

TEST_CASE("a ring's lattice fills the annulus only, with the right area, symmetric about its centre", "[shape]") {
  const Eigen::Vector2d centre(1e-3, -2e-3);
  const double inner = 3e-3, outer = 4e-3, d = 0.1e-3;
  const Ring ring(centre, inner, outer);
  const LatticeFill fill = ring.fill(d);
  REQUIRE(!fill.positions.empty());
  CHECK(fill.spacing.x() == d);
  CHECK(fill.spacing.y() == d);
  double area = 0;
  std::set<std::pair<long, long>> cells;
  for (std::size_t k = 0; k < fill.positions.size(); ++k) {
    const double r = (fill.positions[k] - centre).norm();
    CHECK(r >= inner);
    CHECK(r <= outer);
    CHECK(ring.contains(fill.positions[k]));
    area += fill.areas[k];
    // Cell centres sit at centre + (i + 1/2) d: the index pair names the cell.
    const Eigen::Vector2d offset = (fill.positions[k] - centre) / d;
    cells.insert({std::lround(offset.x() - 0.5), std::lround(offset.y() - 0.5)});
  }
  CHECK(cells.size() == fill.positions.size());  // no cell twice
  // The represented area approaches pi (ro^2 - ri^2): the lattice error is of order the perimeter times d.
  const double exact = std::numbers::pi * (outer * outer - inner * inner);
  CHECK(ring.area() == Approx(exact));
  CHECK(std::abs(area - exact) < 2 * std::numbers::pi * (inner + outer) * d * 0.5);
  CHECK(std::abs(area - exact) / exact < 0.02);
  // Mirror symmetry about both axes through the centre: cell (i, j) has partners (-1-i, j) and (i, -1-j).
  for (const auto& [i, j] : cells) {
    CHECK(cells.count({-1 - i, j}) == 1);
    CHECK(cells.count({i, -1 - j}) == 1);
  }
  // Nothing in the hole, and a point in the hole is not contained.
  CHECK_FALSE(ring.contains(centre));
  CHECK_FALSE(ring.contains(centre + Eigen::Vector2d(outer * 1.01, 0)));
  CHECK(ring.bounds().min().isApprox(centre - Eigen::Vector2d::Constant(outer)));
}

TEST_CASE("a ring is read from JSON in SI and bad radii are named", "[shape][parsing]") {
  const auto shape = makeShape(ringJson(30, 40), "scene.json", "/bodies/0/shape");
  CHECK(shape->kind() == "ring");
  CHECK(shape->area() == Approx(std::numbers::pi * (0.04 * 0.04 - 0.03 * 0.03)));
  CHECK(shape->contains({1e-3 + 0.035, -2e-3}));
  const auto message = [](const nlohmann::json& node) {
    try {
      makeShape(node, "scene.json", "/bodies/0/shape");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(message(ringJson(40, 30)), Catch::Contains("/bodies/0/shape/outer_radius") && Catch::Contains("exceed"));
  CHECK_THAT(message(ringJson(0, 30)), Catch::Contains("/bodies/0/shape/inner_radius"));
  auto unitless = ringJson(30, 40);
  unitless["inner_radius"] = 30;
  CHECK_THAT(message(unitless), Catch::Contains("/bodies/0/shape/inner_radius"));
  auto typo = ringJson(30, 40);
  typo["type"] = "rng";
  CHECK_THAT(message(typo), Catch::Contains("did you mean 'ring'"));
}
