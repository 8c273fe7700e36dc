// Loop driver for instruction counts: integrates the golf trajectory N times
// with one engine, so that the difference of two callgrind runs (N1, N2)
// divided by N2 - N1 is the cost of one trajectory, free of start-up cost.
//   valgrind --tool=callgrind --callgrind-out-file=/dev/null ./build/bench/traj_golf_loop dop853 1e-9 100
// Engines: dopri5, dop853 (traj::integrate) and odeint (Boost.Odeint dopri5).
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "golf.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: traj_golf_loop dopri5|dop853|odeint TOL COUNT\n");
    return 2;
  }
  const std::string_view engine = argv[1];
  const double tol = std::strtod(argv[2], nullptr);
  const long n = std::strtol(argv[3], nullptr, 10);
  if (engine != "dopri5" && engine != "dop853" && engine != "odeint") {
    std::fprintf(stderr, "traj_golf_loop: unknown engine %s\n", argv[1]);
    return 2;
  }
  const traj::Problem p =
      golf::problem(tol, engine == "dop853" ? traj::Method::dop853 : traj::Method::dopri5);
  double sum = 0.0;
  long steps = 0, evals = 0;
  for (long i = 0; i < n; ++i) {
    if (engine == "odeint") {
      sum += golf::odeint_range(tol);
    } else {
      const traj::Summary s = traj::integrate(p, 0.0, nullptr);
      sum += s.range.value();
      steps = s.steps;
      evals = s.rhs_evals;
    }
  }
  std::printf("%s tol %g: range %.12f m, steps %ld, rhs evals %ld\n", argv[1], tol,
              n > 0 ? sum / static_cast<double>(n) : 0.0, steps, evals);
  return 0;
}
