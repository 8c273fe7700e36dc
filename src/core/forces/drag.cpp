#include "forces/drag.hpp"

#include <algorithm>
#include <cmath>

namespace traj {

double SmoothSphereCd::at(double re) {
  // Below 1e-3 the Stokes term dominates completely; clamp so 24/Re stays finite.
  re = std::clamp(re, 1e-3, kMaxRe);
  const double a = re / 5.0;
  const double b = re / 2.63e5;
  const double c = re / 1e6;
  return 24.0 / re + 2.6 * a / (1.0 + std::pow(a, 1.52)) +
         0.411 * std::pow(b, -7.94) / (1.0 + std::pow(b, -8.0)) + 0.25 * c / (1.0 + c);
}

void TableCd::prepare() {
  const std::size_t n = cd.size();
  slope.assign(n, 0.0);
  if (n < 2) return;
  std::vector<double> d(n - 1);  // secant slopes
  for (std::size_t i = 0; i + 1 < n; ++i) d[i] = (cd[i + 1] - cd[i]) / (x[i + 1] - x[i]);
  slope[0] = d[0];
  slope[n - 1] = d[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    // Zero at a local extremum; else the weighted harmonic mean of the secants
    // (Fritsch & Butland), which keeps each interval monotone.
    if (d[i - 1] * d[i] <= 0.0) continue;
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    const double w0 = 2.0 * h1 + h0, w1 = h1 + 2.0 * h0;
    slope[i] = (w0 + w1) / (w0 / d[i - 1] + w1 / d[i]);
  }
  // End slopes: limited to three times the secant so the end intervals stay monotone.
  for (std::size_t e : {std::size_t{0}, n - 1}) {
    const double sec = d[e == 0 ? 0 : n - 2];
    if (slope[e] * sec <= 0.0) slope[e] = 0.0;
    else if (std::fabs(slope[e]) > 3.0 * std::fabs(sec)) slope[e] = 3.0 * sec;
  }
  // The kinks: the rows where the second derivative (or, at the ends, past
  // which C_D is held, the first) differs on the two sides. A flat stretch
  // has none inside it.
  kinks.clear();
  const auto second = [&](std::size_t i, bool at_start) {  // d2Cd/dx2 of interval i at its start or end
    const double h = x[i + 1] - x[i], dy = cd[i + 1] - cd[i];
    return at_start ? (6.0 * dy - 4.0 * h * slope[i] - 2.0 * h * slope[i + 1]) / (h * h)
                    : (-6.0 * dy + 2.0 * h * slope[i] + 4.0 * h * slope[i + 1]) / (h * h);
  };
  constexpr double kSameRel = 1e-9;  // second derivatives equal to this, relative: no kink
  const auto differ = [](double a, double b) { return std::fabs(a - b) > kSameRel * std::max(std::fabs(a), std::fabs(b)); };
  for (std::size_t i = 0; i < n; ++i) {
    bool kink;
    if (i == 0) {
      kink = slope[0] != 0.0 || differ(second(0, true), 0.0);
    } else if (i + 1 == n) {
      kink = slope[n - 1] != 0.0 || differ(second(n - 2, false), 0.0);
    } else {
      kink = differ(second(i - 1, false), second(i, true));
    }
    if (kink) kinks.push_back(x[i]);
  }
}

double TableCd::abscissa(double re, double mach) const {
  return variable == CdVariable::mach ? mach : std::log10(std::max(re, 1e-300));
}

double TableCd::at(double re, double mach) const { return at_x(abscissa(re, mach)); }

double TableCd::row_fraction(double a, double b) const {
  if (!(a != b) || !std::isfinite(a) || !std::isfinite(b)) return 1.0;
  double row;
  if (b > a) {  // the first kink > a
    const auto it = std::upper_bound(kinks.begin(), kinks.end(), a);
    if (it == kinks.end() || !(*it < b)) return 1.0;
    row = *it;
  } else {  // the last kink < a
    const auto it = std::lower_bound(kinks.begin(), kinks.end(), a);
    if (it == kinks.begin() || !(*(it - 1) > b)) return 1.0;
    row = *(it - 1);
  }
  return (row - a) / (b - a);
}

double TableCd::at_x(double v) const {
  if (!(v > x.front())) return cd.front();  // also a NaN abscissa: the first row
  if (v >= x.back()) return cd.back();
  const auto it = std::upper_bound(x.begin(), x.end(), v);
  const std::size_t i = static_cast<std::size_t>(it - x.begin()) - 1;
  const double h = x[i + 1] - x[i];
  const double w = (v - x[i]) / h;
  if (slope.size() != cd.size()) return cd[i] + w * (cd[i + 1] - cd[i]);  // not prepared: linear
  // Cubic Hermite on [i, i+1] with the monotone slopes. The cubic lies between the two
  // rows, but its rounded value may not (on a flat interval, 0.2487 came out as
  // 0.24870000000000003): held between them, as the interpolant promises.
  const double w2 = w * w, w3 = w2 * w;
  const double c = (2 * w3 - 3 * w2 + 1) * cd[i] + (w3 - 2 * w2 + w) * h * slope[i] +
                   (-2 * w3 + 3 * w2) * cd[i + 1] + (w3 - w2) * h * slope[i + 1];
  return std::clamp(c, std::min(cd[i], cd[i + 1]), std::max(cd[i], cd[i + 1]));
}

double cd_at(const CdModel& model, double re, double mach) {
  return std::visit(Overloaded{[](const ConstantCd& m) { return m.cd; },
                               [re](const SmoothSphereCd& m) { return m.at(re); },
                               [re, mach](const TableCd& m) { return m.at(re, mach); }},
                    model);
}

}  // namespace traj
