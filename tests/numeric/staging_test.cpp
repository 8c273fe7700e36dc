// Staged rockets against closed forms: straight up without drag each stage
// adds its own rocket equation u ln(m_ignition / m_burnout) and gravity takes
// g for every second of the burns and the coasts between them; the events
// fall on the known times; each separation drops the spent stage's mass; a
// spent stage flown on in vacuum lands where a thrown body would.
#include <gtest/gtest.h>

#include <cmath>
#include <string_view>

#include "traj/solve.hpp"

namespace traj {
namespace {

// Numeric vs closed form, relative: the integrator runs at its default tolerance (1e-11)
// and each burn is integrated from its exact breakpoint, so the burnout speed
// and height carry only the steps' error (the single-stage rocket's promise).
constexpr double kRel = 1e-9;
constexpr double kTimeTol = 1e-9;   // s, event times (breakpoints: exact up to rounding)
constexpr double kMassRel = 1e-12;  // relative, masses after a burn and a separation (rounding only)
constexpr double kG = 9.8;          // m/s^2

struct Burn {
  double rate, u, prop, dry, delay;
};

// A vertical rocket of constant-burn stages under `payload`, no air.
Problem stack(double payload, std::initializer_list<Burn> burns) {
  Problem p;
  p.gravity = kG;
  p.launch.direction = Vec3(0, 1, 0);
  RocketDef r;
  p.body.mass = payload;
  for (const Burn& b : burns) {
    StageDef s = make_stage(ConstantBurn{b.rate, b.u, b.prop / b.rate}, b.prop);
    s.ignition_delay = b.delay;
    s.dropped_mass = b.dry;
    r.stages.push_back(s);
    p.body.mass += b.dry + b.prop;
  }
  p.rocket = r;
  p.solver.max_time = 2000;
  return p;
}

const FlightEvent* find(const Summary& s, std::string_view name) {
  for (const FlightEvent& e : s.events)
    if (e.name == name) return &e;
  return nullptr;
}

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// Height gained burning from speed v0 for t: v0 t + (u/k)[(1 - kt) ln(1 - kt) + kt] - g t^2/2, k = m'/m0.
double burn_climb(double m0, double rate, double u, double v0, double t) {
  const double k = rate / m0;
  return v0 * t + (u / k) * ((1 - k * t) * std::log(1 - k * t) + k * t) - 0.5 * kG * t * t;
}

TEST(StagingTest, TwoStageBurnoutSpeedIsTheSumOfTheRocketEquations) {
  // Booster: 60 kg propellant at 3 kg/s, u = 2200 m/s, 25 kg dry; sustainer: 15 kg at 1 kg/s, u = 2600 m/s, 8 kg dry;
  // 12 kg above the stages. Once with the sustainer lit at the booster's burnout, once 4 s later.
  for (const double delay : {0.0, 4.0}) {
    SCOPED_TRACE(delay);
    const double payload = 12, r1 = 3, u1 = 2200, p1 = 60, d1 = 25, r2 = 1, u2 = 2600, p2 = 15, d2 = 8;
    const Problem p = stack(payload, {{r1, u1, p1, d1, 0.0}, {r2, u2, p2, d2, delay}});
    const Summary s = solve(p, {}, nullptr);
    ASSERT_TRUE(s.rocket && s.rocket->burnout);
    ASSERT_EQ(s.rocket->stages.size(), 2u);
    const double m0 = payload + d1 + p1 + d2 + p2, m1 = m0 - p1, m2 = m1 - d1, m3 = m2 - p2;
    const double tb1 = p1 / r1, tb2 = p2 / r2, t_ign = tb1 + delay, t_end = t_ign + tb2;
    // Burnout speeds: each stage's rocket equation, less g for all the time so far (burns and coast).
    const double v1 = u1 * std::log(m0 / m1) - kG * tb1;
    const double v_ign = v1 - kG * delay;
    const double v3 = u1 * std::log(m0 / m1) + u2 * std::log(m2 / m3) - kG * t_end;
    const double h1 = burn_climb(m0, r1, u1, 0.0, tb1);
    const double h_ign = h1 + v1 * delay - 0.5 * kG * delay * delay;
    const double h3 = h_ign + burn_climb(m2, r2, u2, v_ign, tb2);
    const StageSummary& a = s.rocket->stages[0];
    const StageSummary& b = s.rocket->stages[1];
    ASSERT_TRUE(a.burnout && a.separation && b.ignition && b.burnout);
    EXPECT_LE(rel(a.burnout->x[4], v1), kRel) << a.burnout->x[4] << " vs " << v1;
    EXPECT_LE(rel(a.burnout->x[1], h1), kRel);
    EXPECT_LE(rel(b.burnout->x[4], v3), kRel) << b.burnout->x[4] << " vs " << v3;
    EXPECT_LE(rel(b.burnout->x[1], h3), kRel) << b.burnout->x[1] << " vs " << h3;
    // The summary's burnout is the last stage's.
    EXPECT_EQ(s.rocket->burnout->t, b.burnout->t);
    EXPECT_EQ(s.rocket->burnout->x, b.burnout->x);
    // Masses: the booster's propellant burned, then its dry mass dropped at the sustainer's ignition.
    EXPECT_LE(rel(a.burnout->x[6], m1), kMassRel);
    EXPECT_LE(rel(a.separation->x[6], m2), kMassRel);
    EXPECT_LE(rel(b.burnout->x[6], m3), kMassRel);
    EXPECT_LE(rel(s.final_state.x[6], m3), kMassRel);
    // The events on the known times, in time order.
    const std::pair<const char*, double> at[] = {
        {"burnout:1", tb1}, {"separation:1", t_ign}, {"ignition:2", t_ign}, {"burnout:2", t_end}};
    for (const auto& [name, t] : at) {
      const FlightEvent* e = find(s, name);
      ASSERT_TRUE(e && e->point) << name;
      EXPECT_NEAR(e->point->t, t, kTimeTol) << name;
    }
    EXPECT_FALSE(find(s, "burnout")) << "several stages number every burnout";
    for (std::size_t i = 1; i < s.events.size(); ++i) EXPECT_LE(s.events[i - 1].point->t, s.events[i].point->t);
    // The coast from the last burnout.
    ASSERT_TRUE(s.apex);
    EXPECT_LE(rel(s.apex->x[1], h3 + v3 * v3 / (2 * kG)), kRel);
    EXPECT_LE(rel(s.apex->t - t_end, v3 / kG), kRel);  // located on the dense output: relative to the coast
    EXPECT_DOUBLE_EQ(s.rocket->total_impulse, r1 * u1 * tb1 + r2 * u2 * tb2);
    EXPECT_DOUBLE_EQ(s.rocket->propellant_mass, p1 + p2);
  }
}

TEST(StagingTest, EjectionCountsFromTheLastBurnout) {
  Problem p = stack(2, {{0.5, 1500, 2, 1, 0.0}, {0.25, 1500, 1, 0.5, 1.5}});
  p.rocket->ejection_delay = 3.0;
  const Summary s = solve(p, {}, nullptr);
  const FlightEvent* e = find(s, "ejection");
  ASSERT_TRUE(e && e->point);
  EXPECT_NEAR(e->point->t, 4.0 + 1.5 + 4.0 + 3.0, kTimeTol);
}

TEST(StagingTest, ThreeStagesSeparateInOrder) {
  const Problem p = stack(1, {{2, 2000, 10, 4, 0.0}, {1, 2000, 4, 2, 0.5}, {0.5, 2000, 1, 0.5, 0.25}});
  const Summary s = solve(p, {}, nullptr);
  const char* order[] = {"liftoff",   "burnout:1",    "separation:1", "ignition:2", "burnout:2",
                         "separation:2", "ignition:3", "burnout:3",    "apogee",     "impact"};
  ASSERT_EQ(s.events.size(), std::size(order));
  for (std::size_t i = 0; i < std::size(order); ++i) EXPECT_EQ(s.events[i].name, order[i]);
  EXPECT_NEAR(find(s, "ignition:3")->point->t, 5.0 + 0.5 + 4.0 + 0.25, kTimeTol);
  EXPECT_LE(rel(find(s, "separation:2")->point->x[6], 1 + 0.5 + 1), kMassRel);  // payload + stage 3
}

TEST(StagingTest, SpentStageInVacuumLandsWhereAThrownBodyWould) {
  Problem p = stack(5, {{2, 1800, 20, 6, 2.0}, {1, 2000, 5, 2, 0.0}});
  const double a = 80 * std::numbers::pi / 180;
  p.launch.direction = Vec3(std::cos(a), std::sin(a), 0);
  p.rocket->rail_length = 2.0;
  p.rocket->track_spent_stages = true;
  const Summary s = solve(p, {}, nullptr);
  ASSERT_EQ(s.status, Status::impact);
  ASSERT_EQ(s.rocket->spent_stages.size(), 1u);
  const SpentStage& sp = s.rocket->spent_stages[0];
  const EventPoint& sep = *s.rocket->stages[0].separation;
  EXPECT_EQ(sp.stage, 1u);
  EXPECT_EQ(sp.mass, 6.0);
  EXPECT_EQ(sp.status, Status::impact);
  ASSERT_TRUE(sp.landing && sp.distance);
  // From the separation state, a vacuum fall: t = (vy + sqrt(vy^2 + 2 g h)) / g, x = x0 + vx t.
  const double h = sep.x[1], vx = sep.x[3], vy = sep.x[4];
  const double tf = (vy + std::sqrt(vy * vy + 2 * kG * h)) / kG;
  EXPECT_NEAR(sp.landing->t, sep.t + tf, kTimeTol);
  EXPECT_EQ(sp.landing->x[1], 0.0);  // on the ground
  EXPECT_LE(rel(sp.landing->x[0], sep.x[0] + vx * tf), kRel);
  EXPECT_NEAR(*sp.distance, sp.landing->x[0], 1e-9);
  // The rocket flies on: its own landing is later and farther.
  EXPECT_GT(s.impact->t, sp.landing->t);
  EXPECT_GT(*s.range, *sp.distance);
}

TEST(StagingTest, SpentStageWithDragLandsOnTheGroundBelowItsTerminalSpeed) {
  Problem p = stack(5, {{2, 1800, 20, 6, 0.0}, {1, 2000, 5, 2, 0.0}});
  p.body.area = 0.02;
  p.body.diameter = 0.16;
  p.drag = DragDef{QuadraticDrag{ConstantCd{0.6}}};
  p.atmosphere.model = AtmosphereModel::constant;
  p.atmosphere.constant.density = 1.2;
  p.rocket->track_spent_stages = true;
  const Summary s = solve(p, {}, nullptr);
  ASSERT_EQ(s.rocket->spent_stages.size(), 1u);
  const SpentStage& sp = s.rocket->spent_stages[0];
  ASSERT_EQ(sp.status, Status::impact);
  ASSERT_TRUE(sp.landing);
  EXPECT_EQ(sp.landing->x[1], 0.0);
  EXPECT_GT(sp.landing->t, s.rocket->stages[0].separation->t);
  const double vt = std::sqrt(2 * 6.0 * kG / (1.2 * 0.6 * 0.02));  // the 6 kg spent stage's terminal speed
  EXPECT_LE(velocity(sp.landing->x).norm(), vt * (1 + 1e-9));
}

TEST(StagingTest, AnUpperStageLitAfterTheLandingNeverIgnites) {
  const Problem p = stack(2, {{0.5, 1500, 2, 1, 0.0}, {0.25, 1500, 1, 0.5, 500.0}});
  const Summary s = solve(p, {}, nullptr);
  ASSERT_EQ(s.status, Status::impact);
  EXPECT_FALSE(s.rocket->burnout);
  EXPECT_FALSE(s.rocket->stages[1].ignition);
  EXPECT_FALSE(find(s, "separation:1"));
  ASSERT_FALSE(s.events.empty());
  EXPECT_EQ(s.events.back().name, "ignition:2");
  EXPECT_FALSE(s.events.back().point);
}

TEST(StagingTest, AFirstStageTooWeakToLiftEndsAtItsBurnout) {
  const Problem p = stack(100, {{0.1, 1000, 1, 1, 0.0}, {1, 2000, 5, 2, 0.0}});  // 100 N against ~1 kN
  const Summary s = solve(p, {}, nullptr);
  EXPECT_EQ(s.status, Status::no_liftoff);
  EXPECT_NEAR(s.final_state.t, 10.0, kTimeTol);
  EXPECT_FALSE(s.rocket->stages[0].separation);
}

}  // namespace
}  // namespace traj
