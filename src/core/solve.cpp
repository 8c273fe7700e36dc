#include "traj/solve.hpp"

#include <algorithm>
#include <cmath>

#include "force_model.hpp"
#include "methods.hpp"
#include "solve_detail.hpp"
#include "observer.hpp"
#include "traj/flight_time.hpp"
#include "traj/spin_drift.hpp"
#include "traj/terminal.hpp"
#include "traj/vacuum.hpp"

namespace traj {

namespace {

std::optional<double> terminal_for(const Problem& p) {
  if (!p.drag || magnus_owns_drag(p)) return std::nullopt;  // C_D varies with spin: no single value
  TerminalInput in;
  in.mass = p.rocket ? burnout_mass(*p.rocket, p.body.mass) : p.body.mass;  // a rocket descends dry
  in.gravity = p.gravity;
  in.area = p.body.area;
  in.diameter = p.body.diameter;
  in.drag = *p.drag;
  in.air = p.atmosphere.at(p.launch.position.y());
  const double v = terminal_velocity(in);
  if (!std::isfinite(v)) return std::nullopt;  // no air to balance gravity (density 0): no such speed
  return v;
}

// A result that overflowed double (a launch at 1e300 m/s) is reported as
// non_finite (without an impact), so the nulls in the output have a stated reason.
void flag_overflow(Summary& s) {
  const auto finite_point = [](const std::optional<EventPoint>& e) {
    return !e || (std::isfinite(e->t) && e->x.allFinite());
  };
  const bool finite = std::isfinite(s.time_of_flight.value_or(0.0)) && std::isfinite(s.range.value_or(0.0)) &&
                      finite_point(s.apex) && finite_point(s.impact) && finite_point(std::optional(s.final_state)) &&
                      std::isfinite(s.max_speed) && std::isfinite(s.max_acceleration) &&
                      std::isfinite(s.stability_factor.value_or(0.0)) && std::isfinite(s.spin_drift.value_or(0.0));
  if (finite) return;
  s.status = Status::non_finite;  // no impact or target point to report: only status impact and target have one
  s.impact.reset();
  s.target.reset();
  s.time_of_flight.reset();
  s.range.reset();
  s.spin_drift.reset();
  std::erase_if(s.events, [](const FlightEvent& e) { return e.name == "impact" || e.name == "target"; });
}

// A spent stage flies on from its separation state as a body of its own: the
// mass it took, the rocket's body size and drag, the same air, wind, Earth,
// gravity, target plane and integrator settings; no thrust, no recovery
// devices, no spin. Its clock starts at the separation; its time limit is
// the default for its own flight.
Problem spent_stage_problem(const Problem& p, double mass, const EventPoint& sep) {
  Problem q;
  q.body = p.body;
  q.body.mass = mass;
  q.launch.position = position(sep.x);
  q.launch.velocity = velocity(sep.x);
  const double v = q.launch.velocity.norm();
  q.launch.direction = v > 0.0 ? Vec3(q.launch.velocity / v) : p.launch.direction;
  q.target = p.target;
  q.gravity = p.gravity;
  q.atmosphere = p.atmosphere;
  q.wind = p.wind;
  q.drag = p.drag;
  q.earth = p.earth;
  q.solver = p.solver;
  q.solver.max_time = default_max_time(q);
  q.solver.max_steps = std::max(p.solver.max_steps, default_max_steps(q));
  return q;
}

// Each stage that separated, flown on to the ground by the same solve().
void track_spent_stages(const Problem& p, Summary& s) {
  RocketSummary& r = *s.rocket;
  for (std::size_t i = 0; i + 1 < r.stages.size(); ++i) {
    const std::optional<EventPoint>& sep = r.stages[i].separation;
    if (!sep) continue;
    SpentStage st;
    st.stage = i + 1;
    st.mass = p.rocket->stages[i].dropped_mass;
    const Summary f = solve(spent_stage_problem(p, st.mass, *sep), SolveOptions{}, nullptr);
    st.status = f.status;
    if (f.status == Status::impact || f.status == Status::ground) {
      EventPoint land = f.final_state;
      land.t += sep->t;  // on the flight clock
      st.landing = land;
      st.distance = std::hypot(land.x[kPosX] - p.launch.position.x(), land.x[kPosZ] - p.launch.position.z());
    }
    r.spent_stages.push_back(st);
  }
}

}  // namespace

bool closed_form_applies(const Problem& p) { return closed_form_blocker(p).empty(); }

std::string_view closed_form_blocker(const Problem& p) {
  if (p.drag) return "drag is on";
  if (p.spin) return "spin is on";
  if (p.rocket) return "a rocket is on";
  if (p.mass_rate) return "mass_rate is on";
  if (p.has_coriolis()) return "the Earth's rotation is on";
  if (!p.recovery.empty()) return "recovery devices are on";
  if (!p.target.ground) return "the scenario has no ground (a shooter's: target.height gives one)";
  if (p.target.distance) return "a target plane is set (target.distance)";
  return {};
}

Summary integrate(const Problem& p, double interval, const SampleSink& sink, const DownrangeGrid& grid,
                  const DownrangeSink& rows) {
  const System sys(p);
  FlightMode mode = sys.launch_mode();  // the driver applies the events' changes to it
  const Rhs f{sys, mode};
  const StateVec x0 = make_state(p.launch.position, p.launch.velocity, p.body.mass);
  FlightObserver tr(p, f, interval, sink, x0, grid, rows);
  const DriveCounts n = drive_method(p, f, mode, tr);
  Summary s = std::move(tr.summary());
  complete_numeric(p, n, s);
  return s;
}

void complete_numeric(const Problem& p, const DriveCounts& n, Summary& s) {
  s.steps = n.steps;
  s.rhs_evals = n.rhs_evals;
  s.rejected_steps = n.rejected;
  s.terminal_velocity = terminal_for(p);
  if (p.spin) {
    s.launch_spin_factor = launch_spin_factor(p);
    if (magnus_owns_drag(p)) s.cd_model = lift_model_name(p.spin->model);
  }
  s.stability_factor = stability_factor(p);
  if (s.impact) s.spin_drift = spin_drift_at(p, s.impact->t);  // at the impact, when there is one
}

Summary solve(const Problem& p, const SolveOptions& opt, const SampleSink& sink, const DownrangeGrid& grid,
              const DownrangeSink& rows) {
  Summary s = closed_form_applies(p) && !p.solver.force_numeric ? VacuumFlight(p).run(opt.interval, sink, grid, rows)
                                                            : integrate(p, opt.interval, sink, grid, rows);
  complete_solve(p, s);
  return s;
}

void complete_solve(const Problem& p, Summary& s) {
  flag_overflow(s);
  if (p.rocket && p.rocket->track_spent_stages && s.rocket) track_spent_stages(p, s);
  if (s.solver == SolverKind::analytic) {  // the closed form's events: its apex and impact
    if (s.apex) s.events.push_back({"apogee", s.apex});
    if (s.impact) s.events.push_back({"impact", s.impact});
  }
}

}  // namespace traj
