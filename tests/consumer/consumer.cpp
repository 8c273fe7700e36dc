// The book's Table 6-1 shot (target at the launch height: 50 m/s at 45 deg, g = 9.8)
// through the installed C++ API, twice: a Problem filled by hand and solved with
// traj::solve, and a scenario's JSON read by traj::io. Each range against the closed
// form R = v0 T cos(phi), T = 2 v0 sin(phi) / g, to kTol relative. Exit 0 when both hold.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "traj/io/scenario.hpp"
#include "traj/solve.hpp"

int main() {
  constexpr double kTol = 1e-12;
  const double v0 = 50.0, phi = 45.0 * std::numbers::pi / 180.0, g = 9.8;
  const double T = 2.0 * v0 * std::sin(phi) / g;
  const double closed = v0 * T * std::cos(phi);

  traj::Problem p;
  p.gravity = g;
  p.launch.velocity = traj::Vec3(v0 * std::cos(phi), v0 * std::sin(phi), 0.0);
  p.launch.direction = p.launch.velocity.normalized();
  const traj::Summary by_hand = traj::solve(p, traj::SolveOptions{}, nullptr);

  const auto scenarios = traj::io::parse_scenarios(R"({"launch": {"speed": 50, "angle": 45}})",
                                                   traj::io::SourceInfo{"consumer", "."}, {});
  const traj::Summary from_json = traj::solve(scenarios.at(0).problem, traj::SolveOptions{}, nullptr);

  int failed = 0;
  for (const auto* s : {&by_hand, &from_json}) {
    const double range = s->range.value_or(NAN);
    const double rel = std::abs(range - closed) / closed;
    std::printf("range %.15g m, closed form %.15g m, relative difference %.3g\n", range, closed, rel);
    if (!(rel <= kTol) || s->status != traj::Status::impact) ++failed;
  }
  return failed == 0 ? 0 : 1;
}
