// SPDX-License-Identifier: MIT
// Richardson extrapolation, the observed order and the cost power law on synthetic sequences with
// a known limit and exponent.
#include <catch2/catch.hpp>
#include <cmath>

#include "crater/study/convergence.hpp"

using crater::study::fitPowerLaw;
using crater::study::richardson;
using Catch::Detail::Approx;

namespace {
double model(double limit, double c, double p, double d) { return limit + c * std::pow(d, p); }
}  // namespace

TEST_CASE("Richardson recovers the limit and order of f = f* + C d^p on a halving ladder", "[convergence][richardson]") {
  for (const auto& [limit, c, p] : {std::tuple{10.0, 3.0, 2.0}, std::tuple{19.0, -4.0, 1.0}, std::tuple{-2.5, 0.7, 1.5}}) {
    const auto fit = richardson(0.4, model(limit, c, p, 0.4), 0.2, model(limit, c, p, 0.2), 0.1, model(limit, c, p, 0.1));
    CAPTURE(limit, c, p);
    CHECK(fit.verdict == "monotone");
    REQUIRE(fit.extrapolated);
    REQUIRE(fit.observed_order);
    CHECK(*fit.extrapolated == Approx(limit).margin(1e-10));
    CHECK(*fit.observed_order == Approx(p).epsilon(1e-10));
    CHECK(fit.reason.empty());
  }
}

TEST_CASE("Richardson solves for the order when the spacing ratio is not constant", "[convergence][richardson]") {
  const double limit = 5.0, c = -2.0, p = 1.3;
  const auto fit = richardson(0.5, model(limit, c, p, 0.5), 0.3, model(limit, c, p, 0.3), 0.2, model(limit, c, p, 0.2));
  CHECK(fit.verdict == "monotone");
  REQUIRE(fit.observed_order);
  CHECK(*fit.observed_order == Approx(p).epsilon(1e-8));
  CHECK(*fit.extrapolated == Approx(limit).margin(1e-8));
}

TEST_CASE("Richardson refuses sequences that are not monotone or do not converge", "[convergence][richardson][flags]") {
  SECTION("oscillating") {
    const auto fit = richardson(0.4, 10.0, 0.2, 11.0, 0.1, 10.5);
    CHECK(fit.verdict == "oscillating");
    CHECK_FALSE(fit.extrapolated);
    CHECK_FALSE(fit.observed_order);
    CHECK(fit.reason.find("not monotone") != std::string::npos);
  }
  SECTION("diverging: the differences grow as d shrinks") {
    const auto fit = richardson(0.4, 1 / 0.4, 0.2, 1 / 0.2, 0.1, 1 / 0.1);
    CHECK(fit.verdict == "diverging");
    CHECK_FALSE(fit.extrapolated);
  }
  SECTION("equal differences: order 0, no convergence") {
    const auto fit = richardson(0.4, 3.0, 0.2, 2.0, 0.1, 1.0);
    CHECK(fit.verdict == "diverging");
  }
  SECTION("constant: the limit is the value, no order") {
    const auto fit = richardson(0.4, 7.0, 0.2, 7.0, 0.1, 7.0);
    CHECK(fit.verdict == "constant");
    REQUIRE(fit.extrapolated);
    CHECK(*fit.extrapolated == 7.0);
    CHECK_FALSE(fit.observed_order);
  }
  SECTION("stalled: the finest two agree, the coarsest does not") {
    const auto fit = richardson(0.4, 6.0, 0.2, 7.0, 0.1, 7.0);
    CHECK(fit.verdict == "stalled");
    CHECK_FALSE(fit.extrapolated);
  }
  SECTION("spacings out of order") {
    CHECK(richardson(0.1, 1, 0.2, 2, 0.4, 3).verdict == "too_few");
  }
}

TEST_CASE("the cost power law is a least-squares fit in log-log", "[convergence][cost]") {
  const std::vector<double> d = {0.4, 0.2, 0.1, 0.05};
  SECTION("exact power law") {
    std::vector<double> wall;
    for (double x : d) wall.push_back(0.02 * std::pow(x, -3.0));
    const auto fit = fitPowerLaw(d, wall);
    REQUIRE(fit.exponent);
    CHECK(*fit.exponent == Approx(-3.0).epsilon(1e-12));
    CHECK(*fit.prefactor == Approx(0.02).epsilon(1e-10));
    CHECK(*fit.r_squared == Approx(1.0).epsilon(1e-12));
    CHECK(fit.points == 4);
  }
  SECTION("scatter: the slope of the least-squares line, not of two end points") {
    // log y = -2.5 log d + e with e = +0.1, -0.1, -0.1, +0.1: symmetric residuals leave the slope at -2.5.
    const std::vector<double> e = {0.1, -0.1, -0.1, 0.1};
    std::vector<double> wall;
    for (std::size_t i = 0; i < d.size(); ++i) wall.push_back(std::exp(-2.5 * std::log(d[i]) + e[i]));
    const auto fit = fitPowerLaw(d, wall);
    CHECK(*fit.exponent == Approx(-2.5).epsilon(1e-12));
    CHECK(*fit.r_squared < 1.0);
    // Two end points alone would say -2.5 too; the middle pair pulls r^2 below one, not the slope.
    const auto ends = fitPowerLaw({d[0], d[3]}, {wall[0], wall[3]});
    CHECK(*ends.exponent == Approx(-2.5).epsilon(1e-12));
  }
  SECTION("unusable points are skipped; fewer than two give a reason") {
    const auto fit = fitPowerLaw({0.4, 0.2}, {1.0, 0.0});
    CHECK_FALSE(fit.exponent);
    CHECK(fit.points == 1);
    CHECK_FALSE(fit.reason.empty());
    CHECK_FALSE(fitPowerLaw({0.2, 0.2}, {1.0, 2.0}).exponent);
  }
}
