#pragma once
// Definition structs: read-only input to the solvers, SI units on every field.
// The io layer fills these from a scenario; the core never sees a unit string.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "traj/atmosphere.hpp"
#include "traj/forces/coriolis.hpp"
#include "traj/forces/drag.hpp"
#include "traj/forces/magnus.hpp"
#include "traj/forces/mass_rate.hpp"
#include "traj/forces/recovery.hpp"
#include "traj/forces/thrust.hpp"
#include "traj/vec.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

struct BodyDef {
  double mass = 1.0;      // kg, > 0
  double diameter = 0.0;  // m, reference length for Re and spin factor (0 = none)
  double area = 0.0;      // m^2, reference (frontal) area; 0 = none
  double length = 0.0;    // m, cylinder length for Kutta-Joukowski lift, bullet length for the twist (0 = none)
};

// A rifled barrel's twist, for the stability factor and the spin drift
// estimate (traj/spin_drift.hpp); needs body mass, diameter and length.
struct TwistDef {
  double length = 0.0;      // m travelled per turn, > 0 ("1:10 in" is 0.254 m)
  bool right_hand = true;   // right-hand twist drifts right (+z), left-hand left
};

struct LaunchDef {
  Vec3 position = Vec3::Zero();  // m; y is altitude above the ground
  Vec3 velocity = Vec3::Zero();  // m/s
  Vec3 direction = Vec3::UnitX();  // unit vector of angle/azimuth (kept when the speed is 0: rockets)

  // The horizontal unit vector of the launch azimuth ("downrange"; +x for a vertical launch).
  Vec3 downrange() const {
    const double h = std::hypot(direction.x(), direction.z());
    return h > 0.0 ? Vec3(direction.x() / h, 0.0, direction.z() / h) : Vec3::UnitX();
  }
};

// The shooter's line of sight (range tables, zeroing): it starts `height`
// above the bore at the muzzle, measured perpendicular to it in the vertical
// plane of the launch azimuth, and rises at `look_angle` above the horizontal
// (uphill > 0) along that azimuth.
struct SightDef {
  double height = 0.0;      // m, >= 0
  double look_angle = 0.0;  // rad, -90..90 deg
};

// Where a flight ends: the horizontal impact plane (the ground, or a plane
// `height` above it) and the shooter's vertical target plane.
struct TargetDef {
  double height = 0.0;  // m, altitude of the horizontal impact plane
  bool ground = true;   // whether that plane is there (a shooter's scenario has none unless it gives one)
  // m, > 0: the vertical target plane, at this slant range along the line of
  // sight (SightDef) from the sight; perpendicular to the horizontal launch
  // azimuth. None: no target plane.
  std::optional<double> distance;
};

enum class Method { dopri5, dop853, rk4, euler };

struct SolverDef {
  Method method = Method::dop853;  // docs/physics.md "Integrators": the fastest that holds range to 1e-9 relative (bench/methods.py)
  double rtol = 1e-11;       // relative tolerance (dopri5, dop853)
  double atol = 1e-11;       // absolute tolerance, SI units of each component (dopri5, dop853)
  double dt = 1e-3;          // s, fixed step (rk4, euler)
  double max_time = 60.0;    // s, the run ends with Status::max_time here (scenarios: traj::default_max_time)
  long max_steps = 10'000'000;  // scenarios: traj::default_max_steps
  double min_step = 1e-12;   // s, below this an adaptive run ends with step_underflow
  double initial_step = 0.0; // s, 0 = chosen automatically
  bool force_numeric = false; // integrate even where the closed form applies (scenarios: solver.numeric, or a method
                              // other than the default; the CLI's --solver numeric/analytic sets solver.numeric)
};

struct WindLayer {
  double altitude = 0.0;     // m, layer floor; the wind applies from here up to the next floor
  Vec3 velocity = Vec3::Zero();  // m/s
  Vec3 direction = Vec3::UnitX();  // unit vector of angle/azimuth (kept when the speed is 0: rockets)
};

// A wind that applies by downrange distance (the x coordinate), as shooters give it.
struct WindSegment {
  double until = 0.0;            // m, x coordinate where the segment ends; it starts where the previous one ends
  Vec3 velocity = Vec3::Zero();  // m/s
};

// At most one of layers and segments is set (the scenario checks it).
struct WindDef {
  Vec3 velocity = Vec3::Zero();      // m/s, below the first layer, beyond the last segment, or everywhere
  std::vector<WindLayer> layers;     // sorted by altitude
  std::vector<WindSegment> segments; // sorted by `until`; segment i applies for until[i-1] <= x < until[i]
  bool varies() const { return !layers.empty() || !segments.empty(); }
  Vec3 at(const Vec3& position) const;  // the wind at a point: the one lookup
};

struct Problem {
  BodyDef body;
  LaunchDef launch;
  SightDef sight;
  TargetDef target;
  double gravity = 9.8;  // m/s^2, > 0, acting along -y
  AtmosphereDef atmosphere;
  WindDef wind;
  std::optional<DragDef> drag;
  std::optional<SpinDef> spin;  // Magnus lift when set
  SolverDef solver;
  std::optional<RocketDef> rocket;        // thrust and burning propellant; body.mass is the launch mass
  std::optional<MassRateDef> mass_rate;   // mass gathered/shed at zero absolute velocity
  std::vector<RecoveryDevice> recovery;   // parachutes, deployed on events
  std::optional<EarthDef> earth;          // the Earth's rotation (Coriolis) when set
  std::optional<TwistDef> twist;          // rifling twist: stability factor and spin drift (drag on)

  bool has_air_forces() const { return drag.has_value() || spin.has_value() || !recovery.empty(); }
  bool has_mass_change() const { return rocket.has_value() || mass_rate.has_value(); }
  bool has_coriolis() const { return earth.has_value() && earth->rotation != 0.0; }
};

}  // namespace traj
