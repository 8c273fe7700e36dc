#include "traj/aim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "events.hpp"
#include "traj/batch.hpp"
#include "traj/solve.hpp"

namespace traj {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;  // kPi / 2 is exactly AimOptions::max_angle
constexpr double kDeg = kPi / 180.0;
constexpr int kAzimuthIterations = 40;

// The options and the family every candidate is made from.
struct Ctx : AimOptions {
  Ctx(const AimOptions& o, const LaunchFamily& f) : AimOptions(o), make(f) {}
  const LaunchFamily& make;
};

// One candidate shot: the flight, or nothing when the target plane is not
// reached descending (below the apex, out of time, ...).
// `p` is the caller's working copy: it becomes the candidate's problem.
std::optional<Summary> fly(Problem& p, const LaunchPolar& l, double target_y, const Ctx& o) {
  std::optional<Problem> q = o.make(l, target_y);
  if (!q) return std::nullopt;  // a launch the scenario does not allow
  p = std::move(*q);
  Summary s = solve(p, SolveOptions{}, nullptr);
  if (!s.impact) return std::nullopt;
  return s;
}

// Every flight fly() returns has an impact, which is its final state (read there: GCC 12
// cannot see that the optional is engaged and warns).
Vec3 offset(const Problem& p, const Summary& s) { return position(s.final_state.x) - p.launch.position; }

// Horizontal distance to the impact, or NaN when the plane is not reached.
double distance(Problem& p, const LaunchPolar& l, double target_y, const Ctx& o) {
  const auto s = fly(p, l, target_y, o);
  if (!s) return kNaN;
  const Vec3 d = offset(p, *s);
  return std::hypot(d.x(), d.z());
}

struct Goal {
  double distance;  // m, horizontal distance launch -> target
  double bearing;   // rad, from +x toward +z (used when z is given)
};

Goal goal_of(const AimTarget& t) {
  if (!t.z) return {std::fabs(t.x), 0.0};
  return {std::hypot(t.x, *t.z), std::atan2(*t.z, t.x)};
}

double miss_of(const Problem& p, const AimTarget& t, const Summary& s) {
  const Vec3 d = offset(p, s);
  if (!t.z) return std::fabs(std::hypot(d.x(), d.z()) - std::fabs(t.x));
  return std::hypot(d.x() - t.x, d.z() - *t.z);
}

// Golden-section search for the maximum of f on [a, b].
template <class F>
double golden_max(F&& f, double a, double b, double tol) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > tol) {
    // An unreachable point (NaN) counts as worse than any reachable one.
    if (fc > fd || std::isnan(fd)) {
      b = d;
      d = c;
      fd = fc;
      c = b - r * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + r * (b - a);
      fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

struct Scan {
  std::vector<double> angle, value;  // value: distance - goal, NaN when unreachable
  std::vector<double> dist;          // the distance itself: a far goal (1e20 m) leaves no trace of it in `value`
};

// The scan's candidates are solved together (traj/batch.hpp: in SIMD
// lanes where the problem allows), each as fly() would.
Scan scan_angles(Problem& p, LaunchPolar l, double y, double goal, const Ctx& o) {
  Scan s;
  const auto n = static_cast<std::size_t>(std::max(o.scan_points, 3));
  std::vector<std::optional<Problem>> candidates(n);  // empty: a launch the scenario does not allow
  std::vector<const Problem*> problems(n, nullptr);
  for (std::size_t i = 0; i < n; ++i) {
    l.angle = o.min_angle + (o.max_angle - o.min_angle) * static_cast<double>(i) / static_cast<double>(n - 1);
    s.angle.push_back(l.angle);
    candidates[i] = o.make(l, y);
    if (candidates[i]) problems[i] = &*candidates[i];
  }
  std::vector<std::optional<Summary>> flights(n);
  solve_batch(problems, flights);
  s.dist.assign(n, kNaN);
  for (std::size_t i = 0; i < n; ++i) {
    if (!flights[i] || !flights[i]->impact) continue;
    const Vec3 d = offset(*candidates[i], *flights[i]);
    s.dist[i] = std::hypot(d.x(), d.z());
  }
  for (double d : s.dist) s.value.push_back(d - goal);
  for (std::size_t i = n; i-- > 0;) {
    if (candidates[i]) {
      p = std::move(*candidates[i]);  // as fly() leaves it: the last candidate made
      break;
    }
  }
  return s;
}

// Maximum of distance(angle) from a scan: refine around the best grid point.
MaxRange refine_max(Problem& p, LaunchPolar l, double y, const Scan& s, const Ctx& o) {
  std::size_t best = s.angle.size();
  for (std::size_t i = 0; i < s.angle.size(); ++i)
    if (!std::isnan(s.dist[i]) && (best == s.angle.size() || s.dist[i] > s.dist[best])) best = i;
  if (best == s.angle.size()) throw std::domain_error("no elevation reaches the target plane");
  const double a = s.angle[best > 0 ? best - 1 : best];
  const double b = s.angle[best + 1 < s.angle.size() ? best + 1 : best];
  auto f = [&](double th) {
    l.angle = th;
    return distance(p, l, y, o);
  };
  MaxRange m;
  m.angle = a < b ? golden_max(f, a, b, o.angle_tol * 100) : s.angle[best];
  const double refined = f(m.angle);
  if (std::isnan(refined) || refined < s.dist[best]) m.angle = s.angle[best];  // flat top, noise
  l.angle = m.angle;
  const auto flight = fly(p, l, y, o);
  m.flight = *flight;
  const Vec3 d = offset(p, m.flight);
  m.range = std::hypot(d.x(), d.z());
  return m;
}

// Root of distance(angle) - goal on [a, b] (a sign change between them).
double angle_root(Problem& p, LaunchPolar l, double y, double goal, double a, double b, double fa, double fb,
                  const Ctx& o) {
  auto f = [&](double th) {
    l.angle = th;
    const double v = distance(p, l, y, o) - goal;
    return std::isnan(v) ? -goal : v;  // treat "not reached" as short
  };
  return brent_root(f, a, b, fa, fb, o.angle_tol);
}

// Re-solves the elevation near `theta` (after an azimuth change): expand a bracket until the sign changes.
std::optional<double> local_angle_root(Problem& p, LaunchPolar l, double y, double goal, double theta,
                                       const Ctx& o) {
  auto f = [&](double th) {
    l.angle = th;
    return distance(p, l, y, o) - goal;
  };
  const double f0 = f(theta);
  if (f0 == 0.0) return theta;
  for (double step = 0.05 * kDeg; step < 10 * kDeg; step *= 2) {
    for (double sgn : {-1.0, 1.0}) {
      const double th = std::clamp(theta + sgn * step, o.min_angle, o.max_angle);
      const double f1 = f(th);
      if (!std::isnan(f0) && !std::isnan(f1) && (f0 > 0) != (f1 > 0)) {
        return sgn < 0 ? angle_root(p, l, y, goal, th, theta, f1, f0, o) : angle_root(p, l, y, goal, theta, th, f0, f1, o);
      }
    }
  }
  return std::nullopt;
}

// With a lateral target, turn the azimuth until the impact lies on the target's bearing.
void correct_azimuth(Problem& p, const AimTarget& t, const Goal& g, AimSolution& sol, bool solve_speed,
                     const Ctx& o) {
  if (!t.z) return;
  for (int it = 0; it < kAzimuthIterations && sol.miss > 0.1 * o.miss_tol; ++it) {
    const Vec3 d = offset(p, sol.flight);
    double turn = g.bearing - std::atan2(d.z(), d.x());
    turn = std::remainder(turn, 2 * kPi);
    LaunchPolar l{sol.speed, sol.angle, sol.azimuth + turn};
    if (solve_speed) {
      auto f = [&](double v) {
        l.speed = v;
        const double r = distance(p, l, t.y, o) - g.distance;
        return std::isnan(r) ? -g.distance : r;
      };
      const double v0 = sol.speed;
      double lo = v0 * 0.98, hi = v0 * 1.02;
      double flo = f(lo), fhi = f(hi);
      for (int k = 0; k < 20 && (flo > 0) == (fhi > 0); ++k) {
        lo *= 0.9;
        hi *= 1.1;
        flo = f(lo);
        fhi = f(hi);
      }
      if ((flo > 0) == (fhi > 0)) return;
      l.speed = brent_root(f, lo, hi, flo, fhi, o.speed_tol);
    } else {
      const auto th = local_angle_root(p, l, t.y, g.distance, sol.angle, o);
      if (!th) return;
      l.angle = *th;
    }
    const auto fl = fly(p, l, t.y, o);
    if (!fl) return;
    sol.speed = l.speed;
    sol.angle = l.angle;
    sol.azimuth = l.azimuth;
    sol.flight = *fl;
    sol.miss = miss_of(p, t, sol.flight);
  }
}

std::optional<AimSolution> finish(Problem& p, const AimTarget& t, const Goal& g, std::string_view arc,
                                  const LaunchPolar& l, bool solve_speed, const Ctx& o) {
  auto fl = fly(p, l, t.y, o);
  if (!fl) return std::nullopt;
  // Built member by member and the flight moved in: aggregate-initialising a copy of the
  // optional-laden Summary trips a GCC 12 -Wmaybe-uninitialized false positive.
  AimSolution s;
  s.arc = arc;
  s.angle = l.angle;
  s.azimuth = l.azimuth;
  s.speed = l.speed;
  s.miss = miss_of(p, t, *fl);
  s.flight = std::move(*fl);
  correct_azimuth(p, t, g, s, solve_speed, o);
  if (!(s.miss <= o.miss_tol)) return std::nullopt;  // a bracket across a discontinuity, not a root
  return s;
}

// The row `distance` downrange of candidate `rel` (the bore above a level
// line of sight), or nothing when the flight ends before it.
std::optional<RangeRow> zero_row(LaunchPolar l, double rel, double distance, const Ctx& o) {
  l.angle = rel;
  std::optional<Problem> q = o.make(l, std::nullopt);
  if (!q) return std::nullopt;
  q->sight.look_angle = 0.0;
  std::optional<RangeRow> row;
  range_table(*q, RangeTableOptions{distance, distance, true}, [&](const RangeRow& r) { row = r; });
  return row;
}

// The hit on the target plane of candidate `rel` (the bore above the line of
// sight, tilted by the look angle), or nothing when the flight ends before it.
std::optional<SightPoint> target_hit(LaunchPolar l, double rel, double look, const Ctx& o) {
  l.angle = rel + look;
  if (!(std::fabs(l.angle) <= kPi / 2)) return std::nullopt;
  std::optional<Problem> q = o.make(l, std::nullopt);
  if (!q) return std::nullopt;
  Summary s = solve(*q, SolveOptions{}, nullptr);
  return s.target;
}

// The bore's angle above the line of sight whose point `row(rel)` lies on the
// line (drop 0) `distance` along it: Brent's method on the drop, bracketed
// from the vacuum estimate; a flight that ends short counts as far below.
template <class Row>
ZeroSolution sight_root(const Problem& p, double speed, double distance, double look, Row&& row, const Ctx& o) {
  ZeroSolution z;
  z.miss = kNaN;
  auto f = [&](double rel) {
    const auto r = row(rel);
    return r ? r->drop : distance;
  };
  const double lim = 89.0 * kDeg;
  // The vacuum estimate: rise the sight height and the fall g D^2 / (2 v^2) over D.
  const double est = std::clamp(
      std::atan((p.sight.height + p.gravity * distance * distance / (2.0 * speed * speed)) / distance), -lim, lim);
  double lo = est, hi = est, flo = f(est), fhi = flo;
  double step = std::max(std::fabs(est), 1e-4);
  if (flo > 0.0) {  // below at the estimate: raise until above
    while (fhi > 0.0 && hi < lim) {
      lo = hi;
      flo = fhi;
      hi = std::min(hi + step, lim);
      fhi = f(hi);
      step *= 2.0;
    }
    if (fhi > 0.0) return z;  // never reaches the line of sight at this distance
  } else if (flo < 0.0) {  // above: lower until below
    while (flo < 0.0 && lo > -lim) {
      hi = lo;
      fhi = flo;
      lo = std::max(lo - step, -lim);
      flo = f(lo);
      step *= 2.0;
    }
    if (flo < 0.0) return z;
  }
  const double rel = brent_root(f, lo, hi, flo, fhi, o.angle_tol);
  const auto r = row(rel);
  if (!r) return z;
  z.sight_angle = rel;
  z.angle = rel + look;
  z.miss = std::fabs(r->drop);
  z.at_zero = *r;
  z.found = z.miss <= o.miss_tol && std::fabs(z.angle) <= kPi / 2;
  return z;
}

}  // namespace

ZeroSolution aim_zero(const Problem& p, const LaunchFamily& family, double distance, const AimOptions& opt) {
  const Ctx o(opt, family);
  const LaunchPolar l = launch_polar(p);
  if (!(distance > 0.0) || !(l.speed > 0.0)) {
    ZeroSolution z;
    z.miss = kNaN;
    return z;
  }
  return sight_root(p, l.speed, distance, p.sight.look_angle,
                    [&](double rel) { return zero_row(l, rel, distance, o); }, o);
}

ZeroSolution aim_target(const Problem& p, const LaunchFamily& family, const AimOptions& opt) {
  const Ctx o(opt, family);
  const LaunchPolar l = launch_polar(p);
  if (!p.target.distance || !(l.speed > 0.0)) {
    ZeroSolution z;
    z.miss = kNaN;
    return z;
  }
  const double look = p.sight.look_angle;
  return sight_root(p, l.speed, *p.target.distance, look, [&](double rel) { return target_hit(l, rel, look, o); }, o);
}

LaunchPolar launch_polar(const Problem& p) {
  // A rocket at rest on the pad points along its launch direction.
  const Vec3& v = p.launch.velocity;
  LaunchPolar l;
  l.speed = v.norm();
  const Vec3 d = l.speed > 0.0 ? Vec3(v / l.speed) : p.launch.direction;
  const double h = std::hypot(d.x(), d.z());
  l.angle = std::atan2(d.y(), h);
  l.azimuth = h > 0.0 ? std::atan2(d.z(), d.x()) : 0.0;
  return l;
}

MaxRange max_range(const Problem& problem, const LaunchFamily& family, const AimOptions& opt) {
  const Ctx o(opt, family);
  Problem p = problem;  // the working copy every candidate flies
  const LaunchPolar l = launch_polar(p);
  const Scan s = scan_angles(p, l, p.target.height, 0.0, o);
  return refine_max(p, l, p.target.height, s, o);
}

AimResult aim_angle(const Problem& problem, const LaunchFamily& family, const AimTarget& t, const AimOptions& opt) {
  const Ctx o(opt, family);
  Problem p = problem;
  const Goal g = goal_of(t);
  LaunchPolar l = launch_polar(p);
  if (t.z) l.azimuth = g.bearing;
  AimResult r;
  const Scan s = scan_angles(p, l, t.y, g.distance, o);
  MaxRange m;
  try {
    m = refine_max(p, l, t.y, s, o);
  } catch (const std::domain_error&) {
    return r;  // the target plane is above every apex
  }
  r.max_range = m.range;
  r.max_range_angle = m.angle;
  const double fmax = m.range - g.distance;
  if (fmax < -o.miss_tol) return r;
  if (fmax <= o.miss_tol) {  // at maximum range the two arcs are one
    l.angle = m.angle;
    if (auto sol = finish(p, t, g, "max", l, false, o)) r.solutions.push_back(*sol);
    r.reachable = !r.solutions.empty();
    return r;
  }
  // Low arc: the sign change nearest below the maximum; high arc: nearest above.
  std::size_t k = 0;
  while (k < s.angle.size() && s.angle[k] < m.angle) ++k;  // first grid point at or above the maximum
  for (std::size_t i = k; i-- > 0;) {
    if (std::isnan(s.value[i])) break;
    if (s.value[i] <= 0.0) {
      l.angle = angle_root(p, l, t.y, g.distance, s.angle[i], m.angle, s.value[i], fmax, o);
      if (auto sol = finish(p, t, g, "low", l, false, o)) r.solutions.push_back(*sol);
      break;
    }
  }
  for (std::size_t i = k; i < s.angle.size(); ++i) {
    if (std::isnan(s.value[i])) break;
    if (s.value[i] <= 0.0) {
      l.angle = angle_root(p, l, t.y, g.distance, m.angle, s.angle[i], fmax, s.value[i], o);
      if (auto sol = finish(p, t, g, "high", l, false, o)) r.solutions.push_back(*sol);
      break;
    }
  }
  r.reachable = !r.solutions.empty();
  return r;
}

AimResult aim_speed(const Problem& problem, const LaunchFamily& family, const AimTarget& t, const AimOptions& opt) {
  const Ctx o(opt, family);
  Problem p = problem;
  const Goal g = goal_of(t);
  LaunchPolar l = launch_polar(p);
  if (t.z) l.azimuth = g.bearing;
  AimResult r;
  auto f = [&](double v) {
    l.speed = v;
    return distance(p, l, t.y, o) - g.distance;
  };
  // Double the speed until the target is passed.
  double v_prev = 0.0, f_prev = kNaN;
  for (double v = 0.25; v <= o.max_speed * 1.0000001; v = std::min(2 * v, v < o.max_speed ? o.max_speed : 2 * v)) {
    const double fv = f(v);
    r.speed_tried = v;
    if (!std::isnan(fv)) r.max_range = std::max(r.max_range, fv + g.distance);
    if (!std::isnan(fv) && fv >= 0.0) {
      double lo = v_prev, flo = f_prev;
      if (std::isnan(flo)) {
        // The plane is reached only above some speed: find it, and start there.
        double a = v_prev, b = v;
        for (int i = 0; i < 80 && b - a > o.speed_tol; ++i) {
          const double mid = 0.5 * (a + b);
          (std::isnan(f(mid)) ? a : b) = mid;
        }
        lo = b;
        flo = f(b);
        if (!(flo < 0.0)) break;  // even the slowest shot that reaches the plane lands beyond the target
      }
      auto froot = [&](double x) {
        const double y = f(x);
        return std::isnan(y) ? -g.distance : y;
      };
      l.speed = brent_root(froot, lo, v, flo, fv, o.speed_tol);
      if (auto sol = finish(p, t, g, "speed", l, true, o)) r.solutions.push_back(*sol);
      break;
    }
    v_prev = v;
    f_prev = fv;
    if (v >= o.max_speed) break;
  }
  r.reachable = !r.solutions.empty();
  return r;
}

}  // namespace traj
