#pragma once
// A scenario's typed values: exactly what the user wrote, each converted to
// SI, nothing derived and nothing checked beyond its type and unit. The one
// way to a Problem is derive() (scenario_derive.cpp); the parser, --set,
// sweeps, Monte Carlo draws, aim and plot --vary all change these values and
// call it. A key the user left out is an empty optional: derive() supplies
// the default, so a default is decided in one place.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "json_reader.hpp"
#include "traj/forces/drag.hpp"
#include "traj/forces/recovery.hpp"
#include "traj/io/motor.hpp"
#include "traj/io/scenario_keys.hpp"
#include "traj/io/scenario.hpp"
#include "traj/io/units.hpp"
#include "traj/vec.hpp"

namespace traj::io::detail {

using OptD = std::optional<double>;  // SI value, or absent

struct BodyValues {
  bool present = false;
  OptD mass;      // kg
  OptD weight;    // N
  OptD diameter;  // m
  OptD radius;    // m
  OptD area;      // m^2
  OptD length;    // m
  OptD twist;     // m per turn ("1:10 in" and "10 in" alike)
  std::optional<std::string> twist_direction;  // "right" or "left", as written
};

struct LaunchValues {
  bool present = false;
  OptD speed;                   // m/s
  OptD angle;                   // rad
  OptD azimuth;                 // rad
  OptD height;                  // m
  OptD x, z;                    // m
  std::optional<Vec3> velocity; // m/s
  OptD zero;                    // m, the elevation is solved to cross the line of sight this far downrange
  OptD sight_height;            // m
  OptD look_angle;              // rad
};

struct DragValues {
  bool present = false;
  OptD linear;                // kg/s
  OptD cd;                    // dimensionless, a number
  bool smooth_sphere = false; // "cd": "smooth_sphere"
  std::string cd_table_path;  // as written ("" = absent)
  std::shared_ptr<const TableCd> cd_table;  // loaded once by the parser
  std::string cd_table_error;                // why it could not be, reported by derive()
  bool cd_table_unreadable = false;          // ... because it could not be read (not: its content is bad)
  std::optional<std::string> model;          // a standard drag function, as written ("G7")
  OptD bc;                                   // kg/m^2, ballistic coefficient
  OptD form_factor;                          // dimensionless, i = C_D / C_D,std
  OptD cd_scale;                             // dimensionless, multiplies the body's C_D
};

struct AtmosphereValues {
  bool present = false;
  std::optional<std::string> model;
  OptD density;              // kg/m^3
  OptD viscosity;            // Pa s
  OptD kinematic_viscosity;  // m^2/s
  OptD site_altitude;        // m
  OptD temperature_offset;   // K
  OptD temperature;          // K (constant model)
  OptD pressure;             // Pa (constant model)
  OptD humidity;             // 0..1, relative humidity (constant model)
};

struct WindLayerValues {
  OptD altitude;                 // m
  std::optional<Vec3> velocity;  // m/s
  OptD speed;                    // m/s, with `from` instead of velocity
  OptD from;                     // rad, the direction it blows from (0 headwind, 90 deg from the right)
};

struct WindSegmentValues {
  OptD until;                    // m downrange of the launch point
  std::optional<Vec3> velocity;  // m/s
  OptD speed;                    // m/s
  OptD from;                     // rad
};

struct WindValues {
  bool present = false;
  bool array_form = false;       // "wind": [x, y, z]
  std::optional<Vec3> velocity;  // m/s
  OptD speed;                    // m/s
  OptD from;                     // rad
  std::vector<WindLayerValues> layers;
  std::vector<WindSegmentValues> segments;
};

struct EarthValues {
  bool present = false;
  OptD latitude;  // rad
  OptD azimuth;   // rad, bearing of +x from true north
  OptD rotation;  // rad/s
};

struct SpinValues {
  bool present = false;
  OptD rate;                     // rad/s
  std::optional<Vec3> axis;      // dimensionless, as written (not normalised)
  std::optional<std::string> model;
  OptD cl;                       // dimensionless
  OptD decay_time;               // s
  std::optional<bool> use_model_cd;
};

struct SolverValues {
  bool present = false;
  std::optional<std::string> method;
  OptD rtol, atol;      // dimensionless
  OptD dt;              // s
  OptD max_time;        // s
  std::optional<long> max_steps;
  OptD min_step;        // s
  OptD initial_step;    // s
  std::optional<bool> numeric;
};

// One motor's keys: a stage's (rocket.stages[i]), or the rocket's own
// (rocket.motor, rocket.burn_rate, ...: a rocket of one stage).
struct StageValues {
  std::string motor_path;  // as written ("" = absent)
  std::shared_ptr<const MotorFile> motor;  // loaded once by the parser
  std::string motor_error;                 // why it could not be, reported by derive()
  bool motor_unreadable = false;           // ... because it could not be read (not: its content is bad)
  OptD propellant_mass;    // kg
  OptD burn_rate;          // kg/s
  OptD exhaust_velocity;   // m/s
  OptD isp;                // s
  OptD burn_time;          // s
  OptD dry_mass;           // kg, a stage's airframe (dropped with it)
  OptD ignition_delay;     // s, a stage's, after the previous stage's burnout
};

struct RocketValues {
  bool present = false;
  StageValues own;         // the keys of a rocket without stages
  bool stages_present = false;       // "stages" written (perhaps empty)
  std::vector<StageValues> stages;   // from the bottom up
  OptD initial_mass;       // kg, the whole rocket at launch
  OptD rail_length;        // m
  std::optional<bool> wait_for_liftoff;
  OptD delay;              // s, ejection after the last stage's burnout
  OptD thrust_scale;       // dimensionless, multiplies every stage's thrust (and so the total impulse)
  std::optional<bool> track_spent_stages;
};

struct RecoveryValues {
  std::optional<std::string> name;
  OptD cd;                 // dimensionless
  OptD diameter;           // m
  OptD area;               // m^2
  std::optional<DeployKind> kind;  // absent: "deploy" left out
  bool deploy_object = false;      // "deploy" written as an object (it can take a delay)
  OptD altitude;           // m (kind altitude)
  OptD time;               // s (kind time)
  OptD delay;              // s
  OptD inflation_time;     // s
  std::optional<bool> replaces_body_drag;
};

struct MassRateValues {
  bool present = false;
  OptD rate;      // kg/s
  OptD min_mass;  // kg
  OptD max_mass;  // kg
  OptD duration;  // s
};

struct ScenarioValues {
  // Where the values came from, for messages: errors name prefix + JSON path.
  std::string prefix;  // "" or "[3]" in a batch
  std::string source;  // file name, "-" or "--set"
  std::size_t index = 0;

  std::optional<std::string> name;
  UnitSystem units = UnitSystem::si;
  std::optional<std::string> declared_case;
  OptD gravity;  // m/s^2
  BodyValues body;
  LaunchValues launch;
  OptD target_height;  // m
  OptD target_distance;  // m, slant range of the vertical target plane along the line of sight
  bool target_present = false;
  DragValues drag;
  AtmosphereValues atmosphere;
  WindValues wind;
  SpinValues spin;
  SolverValues solver;
  OptD output_interval;  // s
  bool output_present = false;
  RocketValues rocket;
  MassRateValues mass_rate;
  std::vector<RecoveryValues> recovery;
  EarthValues earth;
};

// The parser: one scenario object to values. Checks keys, types and units
// only; loads the drag table and motor files (relative to src.base_dir).
// Errors name prefix + the JSON path (not the source).
ScenarioValues read_values(const json& j, const std::string& prefix, const SourceInfo& src, std::size_t index);

// The derivation: values to a validated Scenario with its SI Problem. Every
// default and every cross-field check lives here. Throws InputError naming
// prefix + the JSON path (not the source).
Scenario derive(const ScenarioValues& v);

// A numeric value that can be set directly on the values, by dotted path
// ("launch.angle", "wind.layers.1.velocity.0"): its dimension and where it
// goes, found through the key table's rows (scenario_paths.cpp). Empty when
// the path is not a plain number in these values (a string, a bool, an
// unknown key, wind.N on a wind object, an array element the values lack):
// then the caller sets it on the JSON document and re-reads, which gives the
// same values or the same message as --set.
struct ValueSetter {
  Dim dim = Dim::none;
  const ScenarioKey* key = nullptr;     // the number's row
  const ScenarioKey* parent = nullptr;  // the object holding it, marked present as --set would create it
  std::size_t index = 0;                // the element of the array the key's object is in
  int component = -1;                   // of a vector [x, y, z], else -1
  void operator()(ScenarioValues& v, double si) const;  // si: the value in SI
};
std::optional<ValueSetter> value_setter(const ScenarioValues& v, std::string_view path);
// The dimension of the number at `path` whatever form the scenario gives it
// in (value_setter's paths, and the vector components --set may create), or
// std::nullopt for a path that holds no number of a known dimension.
std::optional<Dim> path_dimension(std::string_view path);
// The scalar paths outside arrays ("gravity", "launch.angle", ...), which
// value_setter knows on any values, for tests.
std::vector<std::string> scalar_value_paths();

}  // namespace traj::io::detail
