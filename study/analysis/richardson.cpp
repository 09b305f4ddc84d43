// SPDX-License-Identifier: MIT
// Richardson extrapolation with the observed order, and the least-squares power law of cost.
#include <cmath>
#include <numeric>

#include "crater/study/convergence.hpp"

namespace crater::study {

namespace {
// (a^p - b^p) / (b^p - 1) with a > b > 1: the ratio of successive differences of C d^p, scaled by d3.
double differenceRatio(double a, double b, double p) { return (std::pow(a, p) - std::pow(b, p)) / (std::pow(b, p) - 1.0); }
}  // namespace

Richardson richardson(double d1, double f1, double d2, double f2, double d3, double f3) {
  Richardson result;
  if (!(d1 > d2 && d2 > d3 && d3 > 0)) {
    result.verdict = "too_few";
    result.reason = "needs three spacings d1 > d2 > d3 > 0";
    return result;
  }
  const double upper = f1 - f2, lower = f2 - f3;
  if (upper == 0 && lower == 0) {
    result.verdict = "constant";
    result.extrapolated = f3;  // the same value on all three rungs: nothing left to extrapolate
    result.reason = "the finest three rungs agree exactly; no order can be observed";
    return result;
  }
  if (lower == 0) {
    result.verdict = "stalled";
    result.reason = "the finest two rungs are equal while the third differs: the order is unbounded (a quantised metric?)";
    return result;
  }
  const double q = upper / lower;  // (f1 - f2) / (f2 - f3)
  if (q < 0) {
    result.verdict = "oscillating";
    result.reason = "not monotone: the differences between the finest three rungs change sign";
    return result;
  }
  // Scaled by d3: a = d1/d3, b = d2/d3; for p -> 0 the ratio tends to ln(a/b)/ln(b).
  const double a = d1 / d3, b = d2 / d3;
  const double at_zero = std::log(a / b) / std::log(b);
  if (q <= at_zero) {
    result.verdict = "diverging";
    result.reason = "monotone, but the differences do not shrink with d (observed order <= 0)";
    return result;
  }
  double p = 0;
  if (std::abs(a / b - b) <= 1e-12 * b) {
    p = std::log(q) / std::log(b);  // constant ratio r: (f1 - f2)/(f2 - f3) = r^p
  } else {
    double lo = 1e-9, hi = 1.0;
    while (differenceRatio(a, b, hi) < q && hi < 64) hi *= 2;
    if (differenceRatio(a, b, hi) < q) {
      result.verdict = "monotone";
      result.reason = "observed order above 64";
      return result;
    }
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (differenceRatio(a, b, mid) < q ? lo : hi) = mid;
    }
    p = 0.5 * (lo + hi);
  }
  result.verdict = "monotone";
  result.observed_order = p;
  result.extrapolated = f3 - lower / (std::pow(b, p) - 1.0);  // f* = f3 - (f2 - f3)/((d2/d3)^p - 1)
  return result;
}

PowerFit fitPowerLaw(const std::vector<double>& x, const std::vector<double>& y) {
  PowerFit fit;
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (x[i] > 0 && y[i] > 0 && std::isfinite(x[i]) && std::isfinite(y[i])) {
      lx.push_back(std::log(x[i]));
      ly.push_back(std::log(y[i]));
    }
  fit.points = lx.size();
  if (lx.size() < 2) {
    fit.reason = "needs two or more rungs with positive values";
    return fit;
  }
  const double n = static_cast<double>(lx.size());
  const double mx = std::accumulate(lx.begin(), lx.end(), 0.0) / n, my = std::accumulate(ly.begin(), ly.end(), 0.0) / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) {
    sxx += (lx[i] - mx) * (lx[i] - mx);
    sxy += (lx[i] - mx) * (ly[i] - my);
    syy += (ly[i] - my) * (ly[i] - my);
  }
  if (!(sxx > 0)) {
    fit.reason = "all rungs have the same spacing";
    return fit;
  }
  const double b = sxy / sxx;  // slope of log y against log x
  fit.exponent = b;
  fit.prefactor = std::exp(my - b * mx);
  fit.r_squared = syy > 0 ? sxy * sxy / (sxx * syy) : 1.0;
  return fit;
}

}  // namespace crater::study
