// The ensemble (traj/ensemble.hpp) against solve(), one trajectory at a
// time, over every kind of problem it integrates in SIMD lanes and some it
// hands back to solve(): the lanes' right-hand side against System's
// evaluation, then whole runs (status, steps, events, figures).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "force_model.hpp"
#include "traj/ensemble.hpp"
#include "traj/io/scenario.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

// The lanes compute what System and solve() compute, operation for
// operation: their results are compared for equality, to the last bit.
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

// Kinds that once ran one by one: every force model now runs in the lanes,
// by its formula over Lanes or lane by lane (its `Lane` type).
const std::vector<std::string> kOtherKinds = {
    R"("drag": {"cd": "smooth_sphere"})",
    R"("drag": {"cd": 0.25}, "spin": {"rate": 30, "model": "kutta_sphere"})",
    R"("drag": {"cd": 0.25}, "atmosphere": {"model": "isa"})",
    R"("drag": {"cd": 0.25}, "earth": {"latitude": 45, "azimuth": 30})",
    R"("drag": {"cd": 0.25}, "wind": {"velocity": [1, 0, 0], "layers": [{"altitude": 3, "velocity": [4, 0, 1]}, {"altitude": 30, "velocity": [6, 0, 2]}]})",
};

// Every shipped scenario's problems (a file may hold several).
std::vector<std::pair<std::string, Problem>> shipped_problems() {
  std::vector<std::pair<std::string, Problem>> out;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(TRAJ_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() == ".json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    int i = 0;
    for (const io::Scenario& s : io::load_scenarios(f.string(), {})) {
      out.emplace_back(f.filename().string() + " #" + std::to_string(i++), s.problem);
    }
  }
  return out;
}

TEST(EnsembleTest, LanesTakeEveryDop853Problem) {
  for (const std::string& k : kLaneKinds) EXPECT_TRUE(lanes_accept(problem_of(golf(k)))) << k;
  for (const std::string& k : kOtherKinds) EXPECT_TRUE(lanes_accept(problem_of(golf(k)))) << k;
  EXPECT_FALSE(lanes_accept(problem_of(golf(R"("drag": {"cd": 0.25}, "solver": {"method": "dopri5"})"))));
  EXPECT_FALSE(lanes_accept(problem_of(golf(""))));  // vacuum: the closed form
}

// The lanes' right-hand side against each lane's System, bit for bit, at
// three states, in each lane's own mode (its devices deployed at 0.1 l s, off
// the rail at 0.05 s: the lanes read each lane's mode); lane l flies problem ps[l].
void expect_lanes_equal_system(const std::vector<Problem>& ps, const std::string& what) {
  std::vector<System> one;
  one.reserve(ps.size());
  for (const Problem& p : ps) one.emplace_back(p);
  LaneSystem f(kLanesOf, one[0]);
  for (int l = 0; l < kLanes; ++l) {
    ASSERT_TRUE(f.same_kind(one[l])) << what << " lane " << l;
    f.set_lane(l, one[l]);
  }
  std::vector<FlightMode> mode(kLanes);
  LaneModes modes{};
  for (int l = 0; l < kLanes; ++l) {
    mode[l] = one[l].launch_mode();
    for (double& at : mode[l].deployed_at) at = std::min(at, 0.1 * l);
    mode[l].left_rail = 0.05;
    modes[l] = &mode[l];
  }
  const double m = ps[0].body.mass;
  for (const StateVec& x0 : {make_state(Vec3(0, 0, 0), Vec3(70, 15, 0), m),
                             make_state(Vec3(30, 8, -2), Vec3(-5, -20, 4), 0.97 * m),
                             make_state(Vec3(0, 1, 0), Vec3(0, 0, 0), 0.9 * m)}) {
    LaneState x{};
    Lanes t = 0.0;
    for (int l = 0; l < kLanes; ++l) {
      StateVec xl = x0;
      xl[3] += l;
      xl[6] *= ps[l].body.mass / m;
      x.set_lane(l, xl);
      t.set(l, 0.25 * l);
    }
    const LaneState dx = f(t, x, modes);
    for (int l = 0; l < kLanes; ++l) {
      const StateVec want = one[l](t[l], x.lane(l), mode[l]);
      for (int i = 0; i < 8; ++i) {
        EXPECT_EQ(dx[i][l], want[i]) << what << " lane " << l << " i " << i;
      }
    }
  }
}

TEST(EnsembleTest, LaneSystemEqualsSystem) {
  std::vector<std::string> kinds = kLaneKinds;
  kinds.insert(kinds.end(), kOtherKinds.begin(), kOtherKinds.end());
  for (const std::string& kind : kinds) {
    std::vector<Problem> ps;
    for (int l = 0; l < kLanes; ++l) {
      ps.push_back(problem_of(golf(kind, 40.0 + 5.0 * l)));
      ps[l].body.mass *= 1.0 + 0.01 * l;  // each lane its own values
    }
    expect_lanes_equal_system(ps, kind);
  }
}

// Lane l's copy of p: launch speed and mass 1 % and 0.1 % apart.
Problem varied(const Problem& p, int l) {
  Problem q = p;
  q.launch.velocity *= 1.0 + 0.01 * l;
  q.body.mass *= 1.0 + 0.001 * l;
  return q;
}

TEST(EnsembleTest, LaneSystemEqualsSystemForEveryShippedScenario) {
  for (const auto& [name, p] : shipped_problems()) {
    if (!lanes_accept(p)) continue;
    std::vector<Problem> ps;
    for (int l = 0; l < kLanes; ++l) ps.push_back(varied(p, l));
    expect_lanes_equal_system(ps, name);
  }
}

void expect_same(double a, double b, const std::string& what) {
  if (std::isnan(b)) {
    EXPECT_TRUE(std::isnan(a)) << what;
  } else {
    EXPECT_EQ(a, b) << what;
  }
}

void expect_same_point(const std::optional<EventPoint>& a, const std::optional<EventPoint>& b,
                       const std::string& what) {
  ASSERT_EQ(a.has_value(), b.has_value()) << what;
  if (!a) return;
  expect_same(a->t, b->t, what + " t");
  for (int i = 0; i < 7; ++i) expect_same(a->x[i], b->x[i], what + " x" + std::to_string(i));
}

void expect_same_runs(const std::vector<Problem>& ps) {
  std::vector<Summary> got(ps.size());
  solve_many(ps, got);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Summary want = solve(ps[i], SolveOptions{}, nullptr);
    const std::string what = "problem " + std::to_string(i);
    EXPECT_EQ(got[i].status, want.status) << what;
    EXPECT_EQ(got[i].solver, want.solver) << what;
    EXPECT_EQ(got[i].steps, want.steps) << what;
    EXPECT_EQ(got[i].rhs_evals, want.rhs_evals) << what;
    expect_same_point(got[i].impact, want.impact, what + " impact");
    expect_same_point(got[i].apex, want.apex, what + " apex");
    expect_same_point(std::optional(got[i].final_state), std::optional(want.final_state), what + " final");
    ASSERT_EQ(got[i].range.has_value(), want.range.has_value()) << what;
    if (want.range) expect_same(*got[i].range, *want.range, what + " range");
    ASSERT_EQ(got[i].time_of_flight.has_value(), want.time_of_flight.has_value()) << what;
    expect_same(got[i].max_speed, want.max_speed, what + " max_speed");
    expect_same(got[i].max_acceleration, want.max_acceleration, what + " max_acceleration");
    ASSERT_EQ(got[i].max_mach.has_value(), want.max_mach.has_value()) << what;
    if (want.max_mach) expect_same(*got[i].max_mach, *want.max_mach, what + " max_mach");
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
}

TEST(EnsembleTest, EveryShippedScenarioRunsAsSolveDoes) {
  // 11 of each (a full pass of the lanes and a partial one): rockets with
  // rails, stages and parachutes, rifles with G1/G7 and wind segments, ISA,
  // Coriolis, C_D(Re) and mass_rate, each as solve() runs it.
  int in_lanes = 0;
  for (const auto& [name, p] : shipped_problems()) {
    in_lanes += lanes_accept(p) ? 1 : 0;
    std::vector<Problem> ps;
    for (int i = 0; i < 11; ++i) ps.push_back(varied(p, i));
    SCOPED_TRACE(name);
    expect_same_runs(ps);
  }
  EXPECT_GE(in_lanes, 30);  // most shipped scenarios are dop853's
}

TEST(EnsembleTest, OtherKindsRunAsSolveDoes) {
  for (const std::string& kind : kOtherKinds) {
    std::vector<Problem> ps;
    for (int i = 0; i < 11; ++i) ps.push_back(problem_of(golf(kind, 10.0 + 9.0 * i)));
    SCOPED_TRACE(kind);
    expect_same_runs(ps);
  }
}

TEST(EnsembleTest, MixedBatchRunsAsSolveDoes) {
  // Kinds of every sort in one call: those unlike the first lane kind go
  // through lanes of their own kind or one by one, and the closed form is
  // solved in place.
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
