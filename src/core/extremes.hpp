#pragma once
// The running extremes of a run: the largest speed, Mach number and
// acceleration. Each is taken at the launch, at the end of every accepted
// step (at a breakpoint, burnout, the left limit: the acceleration just
// before it) and at the run's end, and, inside a step, located where its
// derivative falls through zero:
//   speed: d|v|^2/dt = 2 v.a, exactly, on the dense output;
//   Mach: dM/dt, a central difference along the motion (the air and the
//     wind may vary with the position), on the dense output;
//   acceleration: d|a|^2/dt = 2 a.j from the cubic Hermite of the velocity
//     through the step's ends (v0, a0, v1, a1: no evaluation), and the value
//     at the located time from one evaluation of the system on the dense output.
// A step is searched only when the signs at its ends say a maximum lies
// inside, so the dense output is built for few steps. Private to the core
// (the flight observer runs it).
#include <algorithm>
#include <cmath>
#include <optional>

#include "event_def.hpp"
#include "events.hpp"
#include "integrators/dense.hpp"
#include "rhs.hpp"
#include "traj/problem.hpp"
#include "traj/result.hpp"
#include "traj/vec.hpp"

namespace traj {

class Extremes {
 public:
  Extremes(const Problem& p, const Rhs& f, const StateVec& x0) : f_(f) {
    max_speed_ = velocity(x0).norm();
    if (p.drag) max_mach_ = f.mach(x0);
    max_acceleration_ = acceleration(f(0.0, x0));  // the launch instant counts (a drop: g at t = 0)
  }

  // An accepted step from (t0, x0), f0 = dx/dt there (the right limit), to
  // (t1, x1), f1 = dx/dt there (the left limit at a breakpoint).
  template <class Dense>
  void step(double t0, double t1, const StateVec& x0, const StateVec& f0, const StateVec& x1, const StateVec& f1,
            Dense& dense) {
    max_speed_ = std::max(max_speed_, velocity(x1).norm());
    if (max_mach_) max_mach_ = std::max(*max_mach_, f_.mach(x1));
    max_acceleration_ = std::max(max_acceleration_, acceleration(f1));
    if (!(t1 > t0)) return;
    inside_speed(t0, t1, x0, f0, x1, f1, dense);
    if (max_mach_) inside_mach(t0, t1, x0, f0, x1, f1, dense);
    inside_acceleration(t0, t1, x0, f0, x1, f1, dense);
  }

  // The run's end at x counts too; then the summary's fields.
  void finish(const StateVec& x, Summary& s) {
    max_speed_ = std::max(max_speed_, velocity(x).norm());
    if (max_mach_) max_mach_ = std::max(*max_mach_, f_.mach(x));
    s.max_speed = max_speed_;
    s.max_mach = max_mach_;
    s.max_acceleration = max_acceleration_;
  }

 private:
  // |a| from dx/dt: its velocity part.
  static double acceleration(const StateVec& f) { return f.segment<3>(3).norm(); }

  template <class Dense>
  void inside_speed(double t0, double t1, const StateVec& x0, const StateVec& f0, const StateVec& x1,
                    const StateVec& f1, Dense& dense) {
    if (!(velocity(x0).dot(velocity(f0)) > 0.0 && velocity(x1).dot(velocity(f1)) < 0.0)) return;
    const DenseSegment& seg = dense();
    const auto g = [&](double t) {  // v . dv/dt on the dense output
      double s = 0.0;
      for (int i = 3; i < 6; ++i) {
        const auto [v, a] = seg.at_with_slope(t, i);
        s += v * a;
      }
      return s;
    };
    const double ga = g(t0), gb = g(t1);
    if (!(ga > 0.0 && gb < 0.0)) return;
    const double t = brent_root(g, t0, t1, ga, gb, kEventTol);
    max_speed_ = std::max(max_speed_, velocity(seg.at(t)).norm());
  }

  template <class Dense>
  void inside_mach(double t0, double t1, const StateVec& x0, const StateVec& f0, const StateVec& x1,
                   const StateVec& f1, Dense& dense) {
    const double d = kDifference * (t1 - t0);  // s
    const auto rate = [&](const StateVec& x, const StateVec& f) {  // dM/dt along dx/dt = f
      if (const std::optional<double> exact = f_.sys.mach_rate(x, f)) return *exact;
      return (f_.mach(x + d * f) - f_.mach(x - d * f)) / (2.0 * d);
    };
    if (!(rate(x0, f0) > 0.0 && rate(x1, f1) < 0.0)) return;
    const DenseSegment& seg = dense();
    const auto g = [&](double t) { return (f_.mach(seg.at(t + d)) - f_.mach(seg.at(t - d))) / (2.0 * d); };
    const double ga = g(t0), gb = g(t1);
    if (!(ga > 0.0 && gb < 0.0)) return;
    const double t = brent_root(g, t0, t1, ga, gb, kEventTol);
    max_mach_ = std::max(*max_mach_, f_.mach(seg.at(t)));
  }

  template <class Dense>
  void inside_acceleration(double t0, double t1, const StateVec& x0, const StateVec& f0, const StateVec& x1,
                           const StateVec& f1, Dense& dense) {
    // The cubic Hermite of v through (v0, a0) and (v1, a1): its derivative
    // a(s) = a0 + j0 s + c s^2 on s = t - t0 in [0, h], with a(h) = a1.
    const double h = t1 - t0;
    const Vec3 a0 = velocity(f0), a1 = velocity(f1);
    const Vec3 mean = (velocity(x1) - velocity(x0)) / h;
    const Vec3 j0 = (6.0 * mean - 4.0 * a0 - 2.0 * a1) / h;
    const Vec3 j1 = (-6.0 * mean + 2.0 * a0 + 4.0 * a1) / h;
    const double ga = a0.dot(j0), gb = a1.dot(j1);  // d|a|^2/dt / 2 at the ends
    if (!(ga > 0.0 && gb < 0.0)) return;
    const Vec3 c = (j1 - j0) / (2.0 * h);
    const auto g = [&](double t) {
      const double s = t - t0;
      return (a0 + s * j0 + (s * s) * c).dot(j0 + (2.0 * s) * c);
    };
    const double t = brent_root(g, t0, t1, ga, gb, kEventTol);
    const StateVec x = dense().at(t);
    max_acceleration_ = std::max(max_acceleration_, acceleration(f_(t, x)));
  }

  static constexpr double kDifference = 1e-6;  // central-difference step, a fraction of the step

  const Rhs& f_;
  double max_speed_ = 0.0;
  std::optional<double> max_mach_;
  double max_acceleration_ = 0.0;
};

}  // namespace traj
