#pragma once
// Events located inside a step on its dense output with a bracketed root
// finder, never "the last step before": safeguarded Newton on the dense
// polynomial (locate_crossing), and Brent's method for other functions.
#include <algorithm>
#include <cmath>
#include <utility>

#include "integrators/dense.hpp"

namespace traj {

// Root of g on [a, b] with g(a), g(b) of opposite sign (or zero), to |b - a| <= tol.
template <class G>
double brent_root(G&& g, double a, double b, double ga, double gb, double tol, int max_iter = 200) {
  if (ga == 0.0) return a;
  if (gb == 0.0) return b;
  double c = a, gc = ga, d = b - a, e = d;
  for (int i = 0; i < max_iter; ++i) {
    if ((gb > 0) == (gc > 0)) {
      c = a;
      gc = ga;
      d = e = b - a;
    }
    if (std::fabs(gc) < std::fabs(gb)) {
      a = b;
      b = c;
      c = a;
      ga = gb;
      gb = gc;
      gc = ga;
    }
    const double tol1 = 2.0 * 2.2e-16 * std::fabs(b) + 0.5 * tol;
    const double m = 0.5 * (c - b);
    if (std::fabs(m) <= tol1 || gb == 0.0) return b;
    if (std::fabs(e) >= tol1 && std::fabs(ga) > std::fabs(gb)) {
      double p, q, r;
      const double s = gb / ga;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        q = ga / gc;
        r = gb / gc;
        p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0) q = -q;
      p = std::fabs(p);
      if (2.0 * p < std::min(3.0 * m * q - std::fabs(tol1 * q), std::fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = d;
      }
    } else {
      d = m;
      e = d;
    }
    a = b;
    ga = gb;
    b += std::fabs(d) > tol1 ? d : (m > 0 ? tol1 : -tol1);
    gb = g(b);
  }
  return b;
}

// Root in [ta, tb] of g(t), given as `value_slope(t)` -> {g(t), g'(t)}, with
// ga = g(ta), gb = g(tb) of opposite sign (or a zero); to |error| <= tol.
// Newton's method on the interpolating polynomial, which is smooth and
// nearly linear over one step, kept inside a shrinking bracket (bisection
// when a Newton step would leave it): usually 3-4 evaluations where Brent's
// method needs ~10 (events are located on every impact and apex).
template <class F>
double newton_root(F&& value_slope, double ta, double tb, double ga, double gb, double tol) {
  if (ga == 0.0) return ta;
  if (gb == 0.0) return tb;
  if ((ga > 0.0) == (gb > 0.0)) return std::fabs(ga) < std::fabs(gb) ? ta : tb;  // no crossing: nearest end
  double a = ta, b = tb;  // bracket, g(a) has the sign of ga
  double t = a - ga * (b - a) / (gb - ga);  // secant start
  for (int iter = 0; iter < 100; ++iter) {
    const auto [gt, slope] = value_slope(t);
    if (gt == 0.0) return t;
    if ((gt > 0.0) == (ga > 0.0)) a = t; else b = t;
    const double lo = std::min(a, b), hi = std::max(a, b);
    if (slope != 0.0) {
      const double step = gt / slope;
      if (std::fabs(step) <= tol) return std::clamp(t - step, lo, hi);
      t -= step;
      if (t > lo && t < hi) continue;
    }
    t = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (hi - lo <= tol) return t;
  }
  return t;
}

// Time in [ta, tb] where component i of the dense output equals `level`,
// given a sign change (or a zero) between ta and tb; to |error| <= tol.
inline double locate_crossing(const DenseSegment& seg, int i, double level, double ta, double tb,
                              double tol) {
  const auto g = [&](double t) {
    const auto [v, slope] = seg.at_with_slope(t, i);
    return std::pair<double, double>{v - level, slope};
  };
  return newton_root(g, ta, tb, seg.at(ta, i) - level, seg.at(tb, i) - level, tol);
}

}  // namespace traj
