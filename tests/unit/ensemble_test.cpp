// The ensemble (traj/ensemble.hpp) against solve(), one trajectory at a
// time, over every kind of problem it integrates in SIMD lanes and some it
// hands back to solve(): the lanes' right-hand side against System's
// evaluation, then whole runs (status, steps, events, figures).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "force_model.hpp"
#include "forces/lane_forces.hpp"
#include "traj/ensemble.hpp"
#include "traj/io/scenario.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

constexpr double kRhsTol = 1e-13;  // relative: the same formulas, up to rounding
// Relative agreement of the figures of a run, in units of the run's rtol:
// each lane runs the same loop with arithmetic that differs only in rounding
// (fused multiply-adds, the order of a sum). The first step's error
// estimate is near the rounding floor, so its successor's size, and the
// steps after, may differ slightly: the two runs then agree to the accuracy
// the tolerance buys (README: range within 1e-9 at the default rtol 1e-11),
// not to the last bit.
constexpr double kRunTolPerRtol = 100.0;
double run_tol = 0.0, run_rtol = 1.0;  // set per problem
// Sawicki's C_L has a kink at S = 0.1, where the error estimates of both
// runs are less sharp: there they agree to 1e-7 at rtol 1e-11.
constexpr double kKinkTolPerRtol = 1e4;
constexpr double kStepSampledTol = 1e-2;  // relative

Problem problem_of(const std::string& json) {
  return io::parse_scenarios(json, {"ensemble_test", "."}, {}).at(0).problem;
}

// A golf ball with what `extra` adds (JSON members after the body's).
std::string golf(const std::string& extra, double speed = 70.0) {
  return R"({"body": {"mass": 0.0459, "diameter": 0.0427}, "launch": {"speed": )" + std::to_string(speed) +
         R"(, "angle": 12})" + (extra.empty() ? "" : ", " + extra) + "}";
}

// The lane-integrated kinds: each with its own models.
const std::vector<std::string> kLaneKinds = {
    R"("drag": {"cd": 0.25})",
    R"("drag": {"cd": 0.25, "cd_scale": 1.1}, "wind": [2, 0, -3])",
    R"("drag": {"linear": 0.002})",
    R"("drag": {"cd": 0.25}, "spin": {"rate": 300, "model": "nathan"})",
    R"("drag": {"cd": 0.25}, "spin": {"rate": 300, "model": "nathan", "use_model_cd": false}, "wind": [0, 0, 3])",
    R"("drag": {"cd": 0.25}, "spin": {"rate": -250, "model": "sawicki", "axis": [0, 0.6, 0.8]})",
    R"("drag": {"cd": 0.25}, "spin": {"rate": 300, "model": "ferguson", "decay_time": 4})",
    R"("drag": {"cd": 0.25}, "spin": {"rate": 300, "model": "cl", "cl": 0.15})",
    R"("spin": {"rate": 200, "model": "nathan", "use_model_cd": false})",
    R"("drag": {"cd": 0.3}, "target": {"height": 5})",
    R"("drag": {"cd": 0.3}, "target": {"height": 0.5})",
    R"("drag": {"cd": 0.3}, "solver": {"max_time": 1.5})",
    R"("drag": {"cd": 0.3}, "solver": {"max_steps": 3})",
    R"("drag": {"cd": 0.3}, "solver": {"rtol": 1e-6, "atol": 1e-6})",
    R"("drag": {"cd": 0.3}, "solver": {"initial_step": 0.01})",
};

TEST(EnsembleTest, AcceptsTheLaneKindsOnly) {
  for (const std::string& k : kLaneKinds) EXPECT_TRUE(LaneForces::accepts(problem_of(golf(k)))) << k;
  for (const std::string& k : {std::string(R"("drag": {"cd": "smooth_sphere"})"),
                               std::string(R"("drag": {"cd": 0.25}, "spin": {"rate": 30, "model": "kutta_sphere"})"),  // Kutta
                               std::string(R"("drag": {"cd": 0.25}, "solver": {"method": "dopri5"})"),
                               std::string(R"("drag": {"cd": 0.25}, "atmosphere": {"model": "isa"})"),
                               std::string(R"("drag": {"cd": 0.25}, "earth": {"latitude": 45, "azimuth": 0})"),
                               std::string()}) {  // vacuum: the closed form
    EXPECT_FALSE(LaneForces::accepts(problem_of(golf(k)))) << k;
  }
}

TEST(EnsembleTest, LaneForcesEqualSystem) {
  for (const std::string& kind : kLaneKinds) {
    std::vector<Problem> ps;
    for (int l = 0; l < kLanes; ++l) ps.push_back(problem_of(golf(kind, 40.0 + 5.0 * l)));
    LaneForces f(ps[0]);
    for (int l = 0; l < kLanes; ++l) {
      ASSERT_TRUE(f.same_models(ps[l]));
      ps[l].body.mass *= 1.0 + 0.01 * l;  // each lane its own values
      f.set_lane(l, ps[l]);
    }
    for (const StateVec& x0 : {make_state(Vec3(0, 0, 0), Vec3(70, 15, 0), 0.0459),
                               make_state(Vec3(30, 8, -2), Vec3(-5, -20, 4), 0.05),
                               make_state(Vec3(0, 1, 0), Vec3(0, 0, 0), 0.04)}) {
      LaneState x{};
      Lanes t = 0.0;
      for (int l = 0; l < kLanes; ++l) {
        StateVec xl = x0;
        xl[3] += l;
        xl[6] = ps[l].body.mass;
        x.set_lane(l, xl);
        t.set(l, 0.25 * l);
      }
      const LaneState dx = f(t, x);
      for (int l = 0; l < kLanes; ++l) {
        const StateVec want = System(ps[l])(t[l], x.lane(l));
        for (int i = 0; i < 8; ++i) {
          EXPECT_NEAR(dx[i][l], want[i], kRhsTol * (1.0 + std::fabs(want[i]))) << kind << " lane " << l << " i " << i;
        }
      }
    }
  }
}

double worst = 0.0;  // the largest difference seen, in units of rtol (reported)

void expect_near_rel(double a, double b, const std::string& what) {
  const double scale = std::max(1.0, std::fabs(b));
  worst = std::max(worst, std::fabs(a - b) / scale / run_rtol);
  EXPECT_NEAR(a, b, run_tol * scale) << what;
}

void expect_same_point(const std::optional<EventPoint>& a, const std::optional<EventPoint>& b,
                       const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (!a) return;
  expect_near_rel(a->t, b->t, what + " t");
  for (int i = 0; i < 7; ++i) expect_near_rel(a->x[i], b->x[i], what + " x" + std::to_string(i));
}

void expect_same_runs(const std::vector<Problem>& ps) {
  std::vector<Summary> got(ps.size());
  solve_many(ps, got);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Summary want = solve(ps[i], SolveOptions{}, nullptr);
    const std::string what = "problem " + std::to_string(i);
    const bool kink = ps[i].spin && std::holds_alternative<SawickiLift>(ps[i].spin->model);
    run_rtol = ps[i].solver.rtol;
    run_tol = (kink ? kKinkTolPerRtol : kRunTolPerRtol) * run_rtol;
    EXPECT_EQ(got[i].status, want.status) << what;
    EXPECT_EQ(got[i].solver, want.solver) << what;
    if (want.status == Status::max_steps) {  // the same number of steps, which need not end at the same time
      EXPECT_EQ(got[i].steps, want.steps) << what;
      continue;
    }
    expect_same_point(got[i].impact, want.impact, what + " impact");
    expect_same_point(got[i].apex, want.apex, what + " apex");
    expect_same_point(std::optional(got[i].final_state), std::optional(want.final_state), what + " final");
    ASSERT_EQ(got[i].range.has_value(), want.range.has_value()) << what;
    if (want.range) expect_near_rel(*got[i].range, *want.range, what + " range");
    ASSERT_EQ(got[i].time_of_flight.has_value(), want.time_of_flight.has_value()) << what;
    expect_near_rel(got[i].max_speed, want.max_speed, what + " max_speed");
    // The largest acceleration at the steps' ends: a sample of the steps taken, not a located event.
    EXPECT_NEAR(got[i].max_acceleration, want.max_acceleration, kStepSampledTol * want.max_acceleration) << what;
    ASSERT_EQ(got[i].max_mach.has_value(), want.max_mach.has_value()) << what;
    if (want.max_mach) expect_near_rel(*got[i].max_mach, *want.max_mach, what + " max_mach");
    EXPECT_EQ(got[i].terminal_velocity, want.terminal_velocity) << what;
    EXPECT_EQ(got[i].launch_spin_factor, want.launch_spin_factor) << what;
    ASSERT_EQ(got[i].events.size(), want.events.size()) << what;
    for (std::size_t e = 0; e < want.events.size(); ++e) {
      EXPECT_EQ(got[i].events[e].name, want.events[e].name) << what;
      expect_same_point(got[i].events[e].point, want.events[e].point, what + " " + want.events[e].name);
    }
  }
}

TEST(EnsembleTest, EachKindRunsAsSolveDoes) {
  // 19 of each (two full passes of the lanes and a partial one), launch speeds 10..100 m/s.
  for (const std::string& kind : kLaneKinds) {
    std::vector<Problem> ps;
    for (int i = 0; i < 19; ++i) ps.push_back(problem_of(golf(kind, 10.0 + 5.0 * i)));
    SCOPED_TRACE(kind);
    expect_same_runs(ps);
  }
  std::printf("largest difference from solve() (Sawicki's kink included): %.3g rtol\n", worst);
}

TEST(EnsembleTest, MixedBatchRunsAsSolveDoes) {
  // Kinds of every sort in one call: those unlike the first lane kind, and
  // those outside the lanes (the closed form, Kutta lift, C_D(Re), a rocket
  // on a rail, English units), are solved one by one, in place.
  std::vector<Problem> ps;
  for (int i = 0; i < 6; ++i) {
    ps.push_back(problem_of(golf(kLaneKinds[3], 50.0 + i)));
    ps.push_back(problem_of(golf(kLaneKinds[0], 50.0 + i)));
    ps.push_back(problem_of(golf("", 50.0 + i)));
    ps.push_back(problem_of(golf(R"("drag": {"cd": 0.25}, "spin": {"rate": 30, "model": "kutta_sphere"})", 50.0 + i)));
    ps.push_back(problem_of(golf(R"("drag": {"cd": "smooth_sphere"})", 50.0 + i)));
  }
  ps.push_back(problem_of(R"({"units": "english", "body": {"mass": "0.0459 kg", "diameter": "42.67 mm"},
      "launch": {"speed": "171.5 mph", "angle": 10.4}, "drag": {"cd": 0.25},
      "spin": {"rate": "2545 rpm", "model": "nathan"}})"));
  ps.push_back(problem_of(R"({"body": {"mass": 0.05, "diameter": 0.04}, "drag": {"cd": 0.3},
      "launch": {"speed": 20, "angle": -30, "height": 10}})"));
  expect_same_runs(ps);
}

TEST(EnsembleTest, LaunchOnTheTargetPlaneEndsAtOnce) {
  // Launched downward from the target plane: impact at t = 0, no step taken (the lanes are never used).
  std::vector<Problem> ps(3, problem_of(R"({"body": {"mass": 0.05, "diameter": 0.04}, "drag": {"cd": 0.3},
      "launch": {"speed": 10, "angle": -20}})"));
  std::vector<Summary> got(ps.size());
  solve_many(ps, got);
  for (const Summary& s : got) {
    EXPECT_EQ(s.status, Status::impact);
    EXPECT_EQ(s.steps, 0);
    EXPECT_EQ(s.time_of_flight, 0.0);
  }
}

TEST(EnsembleTest, NamesAnInstructionSet) {
  const std::string isa(ensemble_isa());
  EXPECT_TRUE(isa == "avx512" || isa == "avx2" || isa == "baseline") << isa;
}

}  // namespace
}  // namespace traj
