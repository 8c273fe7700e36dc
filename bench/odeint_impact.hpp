#pragma once
// Boost.Odeint to impact, for the bullet and rocket benchmarks: steps a
// dense-output runge_kutta_dopri5 from (t0, x0) until y < 0 (descending),
// then bisects on its interpolant, as golf.hpp's odeint_range does. State
// layouts start with x, y, z, vx, vy, vz.
#include <cmath>
#include <cstddef>

#include <boost/numeric/odeint.hpp>

namespace odeint_bench {

struct Impact {
  double range = 0.0;  // m, horizontal distance from (0, 0, 0)
  long steps = 0;      // accepted steps
};

template <class State, class Sys>
Impact dense_to_impact(const Sys& sys, const State& x0, double t0, double dt0, double tol, long steps = 0) {
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_dense_output(tol, tol, odeint::runge_kutta_dopri5<State>());
  stepper.initialize(x0, t0, dt0);
  for (;;) {
    stepper.do_step(sys);
    ++steps;
    const State& s = stepper.current_state();
    if (s[1] < 0.0 && s[4] < 0.0) break;
  }
  double lo = stepper.previous_time(), hi = stepper.current_time();
  State x;
  for (int i = 0; i < 60 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    stepper.calc_state(mid, x);
    (x[1] > 0.0 ? lo : hi) = mid;
  }
  stepper.calc_state(hi, x);
  return {std::hypot(x[0], x[2]), steps};
}

}  // namespace odeint_bench
