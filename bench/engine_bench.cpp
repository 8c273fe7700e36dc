// Engine benchmark: one trajectory to impact, traj's driver with dopri5 and
// with dop853 against Boost.Odeint's dense-output runge_kutta_dopri5 on the
// same problem (same forces, impact located on each engine's own dense
// output): the golf ball (bench/golf.hpp, with and without spin), a G7 bullet
// (bench/bullet.hpp) and a rocket on a thrust curve (bench/rocket.hpp). Every
// run reports its range error against a 1e-14 reference (traj dop853).
// Run: ./build/bench/traj_bench
//
// BM_*Golf/9 is the same rtol = atol = 1e-9 for all three engines; the
// BM_Traj*Dop853 runs at other tolerances show the work it needs to reach
// odeint's range error at 1e-9 (compare range_err_m). The Odeint bullet and
// rocket runs also report ref_gap_m, Odeint's own range at 1e-13 against the
// reference: the two sides integrate the same ODE when it is far below range_err_m.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "bullet.hpp"
#include "golf.hpp"
#include "rocket.hpp"
#include "traj/ensemble.hpp"

namespace {

// Results go through DoNotOptimize(const&) only: the non-const overload's
// "+m,r" constraint in libbenchmark 1.7 (Debian 12) lets GCC 12 hand back a
// garbage double (seen here as range_m = 6.9e-310).

// Tolerances: the benchmark argument is -log10(tol).
double tol_of(const benchmark::State& state) { return std::pow(10.0, -static_cast<double>(state.range(0))); }

double reference() {
  static const double ref = golf::reference_range();
  return ref;
}

void report(benchmark::State& state, double r, double ref) {
  state.counters["range_m"] = benchmark::Counter(r);
  state.counters["range_err_m"] = benchmark::Counter(std::fabs(r - ref));
}

void traj_run(benchmark::State& state, const traj::Problem& p, double ref) {
  double r = 0;
  long evals = 0, steps = 0;
  for (auto _ : state) {
    const traj::Summary s = traj::integrate(p, 0.0, nullptr);
    benchmark::DoNotOptimize(s);
    r = s.range.value();
    evals = s.rhs_evals;
    steps = s.steps;
  }
  report(state, r, ref);
  state.counters["rhs_evals"] = benchmark::Counter(static_cast<double>(evals));
  state.counters["steps"] = benchmark::Counter(static_cast<double>(steps));
}

void traj_golf(benchmark::State& state, traj::Method method) {
  traj_run(state, golf::problem(tol_of(state), method), reference());
}

void BM_TrajGolf(benchmark::State& state) { traj_golf(state, traj::Method::dopri5); }
BENCHMARK(BM_TrajGolf)->Arg(9);

void BM_TrajGolfDop853(benchmark::State& state) { traj_golf(state, traj::Method::dop853); }
BENCHMARK(BM_TrajGolfDop853)->Arg(9)->Arg(8)->Arg(7);

void BM_OdeintGolf(benchmark::State& state) {
  const double tol = tol_of(state);
  const double ref = reference();
  double r = 0;
  for (auto _ : state) {
    const double range = golf::odeint_range(tol);
    benchmark::DoNotOptimize(range);
    r = range;
  }
  report(state, r, ref);
}
BENCHMARK(BM_OdeintGolf)->Arg(9);

// The spin issue's full golf case (drag + constant C_L 0.15 backspin + crosswind, g 9.81).
double spin_reference() {
  static const double ref =
      traj::integrate(golf::spin_problem(1e-14, traj::Method::dop853), 0.0, nullptr).range.value();
  return ref;
}

void traj_golf_spin(benchmark::State& state, traj::Method method) {
  traj_run(state, golf::spin_problem(tol_of(state), method), spin_reference());
}

void BM_TrajGolfSpin(benchmark::State& state) { traj_golf_spin(state, traj::Method::dopri5); }
BENCHMARK(BM_TrajGolfSpin)->Arg(9);

void BM_TrajGolfSpinDop853(benchmark::State& state) { traj_golf_spin(state, traj::Method::dop853); }
BENCHMARK(BM_TrajGolfSpinDop853)->Arg(9)->Arg(10)->Arg(11);

void BM_OdeintGolfSpin(benchmark::State& state) {
  const double tol = tol_of(state);
  const double ref = spin_reference();
  double r = 0;
  for (auto _ : state) {
    const double range = golf::odeint_range<golf::OdeGolfSpin>(tol);
    benchmark::DoNotOptimize(range);
    r = range;
  }
  report(state, r, ref);
}
BENCHMARK(BM_OdeintGolfSpin)->Arg(9);

// Odeint on the bullet or the rocket: `impact(tol, evals)` is the case's odeint_impact.
template <class Impact>
void odeint_run(benchmark::State& state, Impact impact, double ref) {
  const double tol = tol_of(state);
  odeint_bench::Impact r;
  for (auto _ : state) {
    const odeint_bench::Impact i = impact(tol, nullptr);
    benchmark::DoNotOptimize(i);
    r = i;
  }
  report(state, r.range, ref);
  state.counters["steps"] = benchmark::Counter(static_cast<double>(r.steps));
  long evals = 0;  // counted outside the timed loop
  impact(tol, &evals);
  state.counters["rhs_evals"] = benchmark::Counter(static_cast<double>(evals));
  state.counters["ref_gap_m"] = benchmark::Counter(std::fabs(impact(1e-13, nullptr).range - ref));
}

// The G7 bullet (6.5 Creedmoor 140 gr, 1 deg, 10 mph crosswind).
double bullet_reference() {
  static const double ref =
      traj::integrate(bullet::problem(1e-14, traj::Method::dop853), 0.0, nullptr).range.value();
  return ref;
}

void BM_TrajBulletG7(benchmark::State& state) {
  traj_run(state, bullet::problem(tol_of(state), traj::Method::dopri5), bullet_reference());
}
BENCHMARK(BM_TrajBulletG7)->Arg(9)->Arg(10)->Arg(11);

void BM_TrajBulletG7Dop853(benchmark::State& state) {
  traj_run(state, bullet::problem(tol_of(state), traj::Method::dop853), bullet_reference());
}
BENCHMARK(BM_TrajBulletG7Dop853)->Arg(9)->Arg(10)->Arg(11);

void BM_OdeintBulletG7(benchmark::State& state) { odeint_run(state, bullet::odeint_impact, bullet_reference()); }
BENCHMARK(BM_OdeintBulletG7)->Arg(9)->Arg(10)->Arg(11);

// The model rocket on the D10 demo thrust curve.
double rocket_reference() {
  static const double ref =
      traj::integrate(rocket::problem(1e-14, traj::Method::dop853), 0.0, nullptr).range.value();
  return ref;
}

void BM_TrajRocket(benchmark::State& state) {
  traj_run(state, rocket::problem(tol_of(state), traj::Method::dopri5), rocket_reference());
}
BENCHMARK(BM_TrajRocket)->Arg(9)->Arg(10)->Arg(11);

void BM_TrajRocketDop853(benchmark::State& state) {
  traj_run(state, rocket::problem(tol_of(state), traj::Method::dop853), rocket_reference());
}
BENCHMARK(BM_TrajRocketDop853)->Arg(9)->Arg(10)->Arg(11);

void BM_OdeintRocket(benchmark::State& state) { odeint_run(state, rocket::odeint_impact, rocket_reference()); }
BENCHMARK(BM_OdeintRocket)->Arg(9)->Arg(10)->Arg(11);

}  // namespace

// Ensembles: 256 spin-golf shots (the Monte Carlo case of bench/run_all.sh:
// Nathan's C_L and C_D fits, 300 rad/s backspin, launch speed 64..76 m/s and
// angle 11..13 deg), solved one by one with solve() and together with
// solve_many() (SIMD lanes); trajectories/s in `shots_per_s`. The two give the
// same figures (tests/unit/ensemble_test.cpp).
std::vector<traj::Problem> ensemble_problems(int tol) {
  std::vector<traj::Problem> ps;
  for (int i = 0; i < 256; ++i) {
    traj::Problem p = golf::problem(std::pow(10.0, -tol), traj::Method::dop853);
    traj::SpinDef s;
    s.rate = 300.0;
    s.model = traj::NathanLift{};
    p.spin = s;
    const double v = 64.0 + 12.0 * i / 255.0, a = (11.0 + 2.0 * ((i * 37) % 256) / 255.0) * std::numbers::pi / 180;
    p.launch.velocity = v * traj::Vec3(std::cos(a), std::sin(a), 0);
    ps.push_back(p);
  }
  return ps;
}

void BM_EnsembleOneByOne(benchmark::State& state) {
  const std::vector<traj::Problem> ps = ensemble_problems(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (const traj::Problem& p : ps) benchmark::DoNotOptimize(traj::solve(p, {}, nullptr));
  }
  state.counters["shots_per_s"] =
      benchmark::Counter(static_cast<double>(ps.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EnsembleOneByOne)->Arg(11);

void BM_EnsembleLanes(benchmark::State& state) {
  const std::vector<traj::Problem> ps = ensemble_problems(static_cast<int>(state.range(0)));
  std::vector<traj::Summary> out(ps.size());
  for (auto _ : state) {
    traj::solve_many(ps, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["shots_per_s"] =
      benchmark::Counter(static_cast<double>(ps.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(std::string(traj::ensemble_isa()));
}
BENCHMARK(BM_EnsembleLanes)->Arg(11);

BENCHMARK_MAIN();
