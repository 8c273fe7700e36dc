#pragma once
// What a solver produces: samples streamed to a sink, and a summary.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "traj/status.hpp"
#include "traj/vec.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

// Values derived from the state at one instant, for output columns.
struct Diagnostics {
  double reynolds = 0.0;  // Re of the air-relative flow (drag on)
  double cd = 0.0;        // drag coefficient in use (drag on)
  double mach = 0.0;      // Mach number of the air-relative flow, |v - wind| / c
  double spin = 0.0;      // rad/s, current spin rate (spin on)
  double cl = 0.0;        // lift coefficient in use (spin on)
  double thrust = 0.0;    // N (rocket on)
};

struct Sample {
  double t = 0.0;     // s
  StateVec x;         // position, velocity, mass (SI)
  Diagnostics diag;
  std::string event;  // the event on this row ("apogee", "deploy:main", ...), "" on a grid row
};

// Called for each output row, in time order.
using SampleSink = std::function<void(const Sample&)>;

struct EventPoint {
  double t = 0.0;
  StateVec x = StateVec::Zero();
};

// One stage's events (none: the run ended first).
struct StageSummary {
  std::optional<EventPoint> ignition;    // stage 1: the launch state at t = 0
  std::optional<EventPoint> burnout;     // the state at its burnout (the mass still on)
  std::optional<EventPoint> separation;  // the state just after it dropped off (never for the last stage)
};

// A spent stage flown on from its separation (RocketDef::track_spent_stages):
// its own run, on the flight clock (t = 0 at the rocket's launch).
struct SpentStage {
  std::size_t stage = 0;              // 1 = the bottom stage
  double mass = 0.0;                  // kg, what it took with it
  Status status = Status::impact;     // how its run ended (impact: it landed on the target plane)
  std::optional<EventPoint> landing;  // on the target plane, or on the ground below a higher one (none: it did not land)
  std::optional<double> distance;     // m, horizontal distance of the landing from the rocket's launch point
};

// Rocket events (numeric solver, rocket on).
struct RocketSummary {
  std::optional<double> liftoff_time;  // s, when it left the pad (none: it never did)
  std::optional<EventPoint> burnout;   // state at the last stage's burnout (none: the run ended first)
  std::optional<EventPoint> rail_exit; // state leaving the rail (rail_length > 0)
  double total_impulse = 0.0;          // N s, of every stage's motor
  double propellant_mass = 0.0;        // kg, of every stage
  std::vector<StageSummary> stages;    // bottom up, one per stage (a single-motor rocket has one)
  std::vector<SpentStage> spent_stages;  // the dropped stages that separated, when tracked
};

// A named moment of the flight (liftoff, rail_exit, burnout, apogee,
// ejection, deploy:NAME, impact; with stages burnout:N, separation:N,
// ignition:N), located inside its step. A recovery device that never
// deployed, and an upper stage that never ignited, are listed last, without a point.
struct FlightEvent {
  std::string name;
  std::optional<EventPoint> point;
};

// A point of the flight measured against the shooter's line of sight
// (Problem::sight, traj::sightline): a range table's row, the hit on the
// target plane. SI; the io layer converts (MOA, mil, inches).
struct SightPoint {
  double distance = 0.0;       // m, slant range of the point along the line of sight, from the sight
  double horizontal = 0.0;     // m, downrange of the launch point along the azimuth (horizontal)
  double t = 0.0;              // s
  StateVec x = StateVec::Zero();  // the state there
  double lateral = 0.0;        // m, to the right of the vertical plane of the azimuth through the launch point
  double speed = 0.0;          // m/s, |v|
  double mach = 0.0;           // |v - wind| / c, at the body's altitude
  double drop = 0.0;           // m, below the line of sight (perpendicular to it, in the vertical plane)
  double windage = 0.0;        // m, to the right of the line of sight
  double drop_angle = 0.0;     // rad, the drop seen from the sight: atan2(drop, distance along the line)
  double windage_angle = 0.0;  // rad, likewise
  double energy = 0.0;         // J, m v^2 / 2
  double path_angle = 0.0;     // rad, flight-path angle above the horizontal (negative descending)
  // m, Litz's estimate at t (traj::spin_drift_at: + right for a right-hand twist), when the
  // problem has a twist and drag; else none. Not part of windage: the point-mass flight does not drift.
  std::optional<double> spin_drift;
};

// What a run says happened. `final_state` is always there; the event fields
// only when the event happened:
//   impact, time_of_flight, range: the body reached the target plane descending
//     (status impact; the plane is the ground when target.height is 0). A run
//     that stopped first (max_time, ...) or came down to the ground below a
//     higher plane (status ground) has none.
//   target: the body reached the shooter's vertical target plane (status target).
//   apex: the highest point where the vertical speed crossed zero from + to -.
//     A body launched level or downward that never rises, or a run stopped
//     while still climbing, has none.
// Which solver produced a summary: the closed form (gravity only) or the
// integrator. Its text ("analytic", "numeric") is io's.
enum class SolverKind { analytic, numeric };

struct Summary {
  Status status = Status::impact;
  SolverKind solver = SolverKind::analytic;
  std::optional<double> time_of_flight;  // s, launch to impact
  std::optional<double> range;           // m, horizontal distance launch -> impact
  std::optional<EventPoint> apex;        // highest point where vy turned from + to -
  std::optional<EventPoint> impact;      // on the target plane (status impact)
  EventPoint final_state;                // where the run ended: the impact, the ground, or the last step
  double max_speed = 0.0;                // m/s
  std::optional<double> max_mach;        // largest Mach number of the air-relative flow (numeric, drag on)
  double max_acceleration = 0.0;         // m/s^2 (numeric solver)
  long steps = 0;                        // accepted integrator steps (0 for analytic)
  long rhs_evals = 0;                    // right-hand side evaluations (0 for analytic)
  long rejected_steps = 0;               // attempts the error estimate rejected (adaptive methods)
  std::optional<double> terminal_velocity;  // m/s, when there is drag (and its C_D does not follow the spin)
  std::optional<double> launch_spin_factor; // S = r |omega0| / |v0 - wind| at launch (spin on)
  std::optional<std::string_view> cd_model; // the spin model whose C_D fit replaces drag.cd ("nathan", "ferguson"), when one does
  std::optional<RocketSummary> rocket;      // when a rocket is on
  std::vector<FlightEvent> events;          // in time order (numeric solver; the closed form: apogee, impact)
  std::optional<double> stability_factor;   // Miller's Sg at the muzzle (body.twist and drag on)
  std::optional<double> spin_drift;         // m along z at the impact, Litz's estimate (body.twist and drag on, status impact)
  std::optional<SightPoint> target;         // on the vertical target plane (status target)
};

double impact_angle_deg(const Vec3& v);  // below the horizontal, positive when descending

}  // namespace traj
