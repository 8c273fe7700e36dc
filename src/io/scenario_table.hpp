#pragma once
// The table of scenario keys (traj/io/scenario_keys.hpp): one row per key,
// each object's keys in the order the parser lists them in its "expected one
// of" message. Private to traj_io: the rows point into the typed values, and
// derive() takes its defaults from them by name, checked when it compiles
// (key("launch.height")).
#include <array>
#include <cstddef>
#include <string_view>

#include "scenario_access.hpp"
#include "traj/io/scenario_keys.hpp"

namespace traj::io::detail::keys {

using K = KeyKind;
using O = ScenarioObjectId;

template <std::size_t N>
constexpr std::array<std::string_view, N> names_of(const ScenarioKey (&keys)[N]) {
  std::array<std::string_view, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = keys[i].name;
  return out;
}

// A field of the values, and a field of element i of an array (nothing past its end).
#define AT(FIELD) [](ScenarioValues& v, std::size_t) -> Slot { return {&v.FIELD}; }
#define ITEM(LIST, FIELD)                                       \
  [](ScenarioValues& v, std::size_t i) -> Slot {                \
    if (i >= v.LIST.size()) return {};                          \
    return {&v.LIST[i].FIELD};                                  \
  }

// The rows whose field depends on the form the scenario gives.
// "wind": [x, y, z] is wind.velocity's vector; the object form's present flag otherwise.
inline constexpr KeyAccess kWindForm = [](ScenarioValues& v, std::size_t) -> Slot {
  if (v.wind.array_form) return {&v.wind.velocity};
  return {&v.wind.present};
};
inline constexpr KeyAccess kDragCd = [](ScenarioValues& v, std::size_t) -> Slot {
  return {NumberOrWord{&v.drag.cd, &v.drag.smooth_sphere}};
};
// recovery[i].deploy in its object form only (a word holds no keys), and in
// it the one trigger it gives: --set on another would make two.
inline constexpr KeyAccess kDeployForm = [](ScenarioValues& v, std::size_t i) -> Slot {
  if (i >= v.recovery.size() || !v.recovery[i].deploy_object) return {};
  return {&v.recovery[i].deploy_object};
};
inline constexpr KeyAccess kDeployAltitude = [](ScenarioValues& v, std::size_t i) -> Slot {
  if (i >= v.recovery.size() || v.recovery[i].kind != DeployKind::altitude) return {};
  return {&v.recovery[i].altitude};
};
inline constexpr KeyAccess kDeployTime = [](ScenarioValues& v, std::size_t i) -> Slot {
  if (i >= v.recovery.size() || v.recovery[i].kind != DeployKind::time) return {};
  return {&v.recovery[i].time};
};
inline constexpr KeyAccess kDeployDelay = [](ScenarioValues& v, std::size_t i) -> Slot {
  if (i >= v.recovery.size()) return {};
  return {&v.recovery[i].delay};
};

inline constexpr std::string_view kUnits[] = {"si", "english", "SI", "English"};
inline constexpr std::string_view kCases[] = {"same_level", "target_higher", "target_lower", "dropped"};
inline constexpr std::string_view kTwistDirections[] = {"right", "left"};
inline constexpr std::string_view kSmoothSphere[] = {"smooth_sphere"};
inline constexpr std::string_view kDragModels[] = {"G1", "G2", "G5", "G6", "G7", "G8", "GI", "GS", "RA4"};
inline constexpr std::string_view kAtmosphereModels[] = {"constant", "isa"};
inline constexpr std::string_view kSpinModels[] = {"kutta_sphere", "kutta_cylinder", "cl", "nathan", "sawicki", "ferguson"};
inline constexpr std::string_view kMethods[] = {"dop853", "dopri5", "rk4", "euler"};
inline constexpr std::string_view kDeployEvents[] = {"apogee", "ejection"};

inline constexpr ScenarioKey kRoot[] = {
    {"name", K::text, Dim::none, {}, O::count_, "scenario1, scenario2, ... (the position in the batch)",
     "Label carried into every output.", AT(name)},
    {"units", K::word, Dim::none, kUnits, O::count_, "si",
     "Unit system of bare numbers in the scenario and of every number printed.", nullptr, default_word("si"), &detail::read_units},
    {"case", K::word, Dim::none, kCases, O::count_, "from the heights",
     "Optional check of the launch case; an error if the heights say otherwise.", AT(declared_case)},
    {"gravity", K::quantity, Dim::acceleration, {}, O::count_, "9.8 m/s^2 (SI), 32.2 ft/s^2 (English)",
     "Acceleration of gravity, along -y.", AT(gravity), default_by_units(9.8, 32.2)},
    {"body", K::object, Dim::none, {}, O::body, "", "The projectile: mass, size, rifling twist.", AT(body.present)},
    {"launch", K::object, Dim::none, {}, O::launch, "", "Launch point, speed and direction; sight line and zero.", AT(launch.present)},
    {"target", K::object, Dim::none, {}, O::target, "", "The flat impact plane, and a shooter's target.", AT(target_present)},
    {"drag", K::object, Dim::none, {}, O::drag, "none (vacuum)",
     "Air drag: exactly one of linear, cd, cd_table, model.", AT(drag.present)},
    {"atmosphere", K::object, Dim::none, {}, O::atmosphere, "", "The air: density, viscosity, temperature, ISA.", AT(atmosphere.present)},
    {"wind", K::vector3_or_object, Dim::speed, {}, O::wind, "none",
     "Wind: [wx, wy, wz], or an object with velocity or speed/from, layers by altitude or segments by distance.", kWindForm, {}, &detail::read_wind},
    {"spin", K::object, Dim::none, {}, O::spin, "none", "Spin and Magnus lift.", AT(spin.present)},
    {"solver", K::object, Dim::none, {}, O::solver, "", "The integrator and its limits.", AT(solver.present)},
    {"output", K::object, Dim::none, {}, O::output, "", "Trajectory output.", AT(output_present)},
    {"rocket", K::object, Dim::none, {}, O::rocket, "none", "Thrust: a motor file or a constant burn; stages.", AT(rocket.present)},
    {"mass_rate", K::object, Dim::none, {}, O::mass_rate, "none", "A constant rate of mass gain or loss.", AT(mass_rate.present)},
    {"recovery", K::object_array, Dim::none, {}, O::recovery, "none",
     "Recovery devices (parachutes, streamers), each deployed by an event.", AT(recovery), {}, &detail::read_recovery},
    {"earth", K::object, Dim::none, {}, O::earth, "none", "The Earth's rotation (Coriolis).", AT(earth.present)},
};

inline constexpr ScenarioKey kBody[] = {
    {"mass", K::quantity, Dim::mass, {}, O::count_, "1 kg", "Mass (or give weight).", AT(body.mass), default_number(1.0)},
    {"weight", K::quantity, Dim::force, {}, O::count_, "", "Weight instead of mass: mass = weight / g.", AT(body.weight)},
    {"diameter", K::quantity, Dim::length, {}, O::count_, "", "Reference diameter (drag area and Reynolds length).", AT(body.diameter)},
    {"radius", K::quantity, Dim::length, {}, O::count_, "", "Reference radius, instead of diameter.", AT(body.radius)},
    {"area", K::quantity, Dim::area, {}, O::count_, "the circle of the diameter", "Reference (drag) area.", AT(body.area)},
    {"length", K::quantity, Dim::length, {}, O::count_, "", "Bullet length, for the stability factor.", AT(body.length)},
    {"twist", K::quantity, Dim::length, {}, O::count_, "none",
     "Rifling twist, length per turn (\"1:10 in\" or \"10 in\"): stability factor and spin drift.", AT(body.twist), {}, &detail::read_twist},
    {"twist_direction", K::word, Dim::none, kTwistDirections, O::count_, "right", "Hand of the rifling twist.", AT(body.twist_direction), default_word("right")},
};

inline constexpr ScenarioKey kLaunch[] = {
    {"speed", K::quantity, Dim::speed, {}, O::count_, "", "Launch speed (>= 0).", AT(launch.speed)},
    {"angle", K::quantity, Dim::angle, {}, O::count_, "0 (90 for a rocket)", "Elevation, -90...90.", AT(launch.angle), default_number(0.0)},
    {"azimuth", K::quantity, Dim::angle, {}, O::count_, "0", "Direction from +x toward +z.", AT(launch.azimuth), default_number(0.0)},
    {"height", K::quantity, Dim::length, {}, O::count_, "0", "Launch altitude above the ground (>= 0).", AT(launch.height), default_number(0.0)},
    {"velocity", K::vector3, Dim::speed, {}, O::count_, "", "[vx, vy, vz] instead of speed/angle/azimuth.", AT(launch.velocity)},
    {"x", K::quantity, Dim::length, {}, O::count_, "0", "Horizontal launch position along x.", AT(launch.x), default_number(0.0)},
    {"z", K::quantity, Dim::length, {}, O::count_, "0", "Horizontal launch position along z.", AT(launch.z), default_number(0.0)},
    {"zero", K::quantity, Dim::length, {}, O::count_, "",
     "Instead of angle: the elevation that crosses the line of sight this far downrange.", AT(launch.zero)},
    {"sight_height", K::quantity, Dim::length, {}, O::count_, "0", "Line of sight above the bore at the muzzle.", AT(launch.sight_height), default_number(0.0)},
    {"look_angle", K::quantity, Dim::angle, {}, O::count_, "0", "Line of sight's angle above the horizontal.", AT(launch.look_angle), default_number(0.0)},
};

inline constexpr ScenarioKey kTarget[] = {
    {"height", K::quantity, Dim::length, {}, O::count_, "0 (none for a shooter's scenario)",
     "Altitude of the flat impact plane (>= 0); a shooter's scenario has one only when given.", AT(target_height), default_number(0.0)},
    {"distance", K::quantity, Dim::length, {}, O::count_, "none",
     "A vertical target plane this far along the line of sight (the slant range); the run ends on it.", AT(target_distance)},
};

inline constexpr ScenarioKey kDrag[] = {
    {"linear", K::quantity, Dim::mass_rate, {}, O::count_, "", "Linear drag F = -k v_rel: k.", AT(drag.linear)},
    {"cd", K::quantity_or_word, Dim::none, kSmoothSphere, O::count_, "",
     "Constant drag coefficient, or \"smooth_sphere\" for C_d(Re) of a smooth sphere.", kDragCd},
    {"cd_table", K::text, Dim::none, {}, O::count_, "",
     "CSV file of C_d against Re or Mach, relative to the scenario file (--set: the current directory), then TRAJ_DATA_PATH, then share/traj/data.", nullptr, {}, &detail::read_cd_table},
    {"model", K::word, Dim::none, kDragModels, O::count_, "", "A standard drag function (any letter case).", AT(drag.model), {}, nullptr, true},
    {"bc", K::quantity, Dim::areal_density, {}, O::count_, "", "Ballistic coefficient of the standard drag function.", AT(drag.bc)},
    {"form_factor", K::quantity, Dim::none, {}, O::count_, "", "Form factor instead of bc (with body mass and diameter).", AT(drag.form_factor)},
    {"cd_scale", K::quantity, Dim::none, {}, O::count_, "1", "Multiplies the body's C_D (> 0).", AT(drag.cd_scale), default_number(1.0)},
};

inline constexpr ScenarioKey kAtmosphere[] = {
    {"model", K::word, Dim::none, kAtmosphereModels, O::count_, "constant",
     "Constant air, or the 1976 US Standard Atmosphere.", AT(atmosphere.model), default_word("constant")},
    {"density", K::quantity, Dim::density, {}, O::count_, "1.225 kg/m^3 (SI), 0.00237 slug/ft^3 (English)",
     "Constant air density.", AT(atmosphere.density), default_by_units(1.225, 0.00237)},
    {"viscosity", K::quantity, Dim::dynamic_viscosity, {}, O::count_, "1.7894e-5 Pa*s", "Dynamic viscosity.", AT(atmosphere.viscosity), default_number(1.7894e-5)},
    {"kinematic_viscosity", K::quantity, Dim::kinematic_viscosity, {}, O::count_, "",
     "Kinematic viscosity, instead of viscosity.", AT(atmosphere.kinematic_viscosity)},
    {"site_altitude", K::quantity, Dim::length, {}, O::count_, "0", "(isa) altitude of the ground above sea level.", AT(atmosphere.site_altitude), default_number(0.0)},
    {"temperature_offset", K::quantity, Dim::temperature_delta, {}, O::count_, "0",
     "(isa) added to the standard temperature.", AT(atmosphere.temperature_offset), default_number(0.0)},
    {"temperature", K::quantity, Dim::temperature, {}, O::count_, "15 degC (59 degF)",
     "(constant) air temperature: speed of sound, viscosity.", AT(atmosphere.temperature), default_number(288.15)},
    {"pressure", K::quantity, Dim::pressure, {}, O::count_, "101325 Pa (the density is then density's default)",
     "(constant) station pressure: the density of moist air.", AT(atmosphere.pressure), default_number(101325.0)},
    {"humidity", K::quantity, Dim::fraction, {}, O::count_, "0", "(constant) relative humidity, 0-1 or \"50 %\".", AT(atmosphere.humidity), default_number(0.0)},
};

inline constexpr ScenarioKey kWind[] = {
    {"velocity", K::vector3, Dim::speed, {}, O::count_, "", "[wx, wy, wz].", AT(wind.velocity)},
    {"speed", K::quantity, Dim::speed, {}, O::count_, "", "Horizontal wind speed, with from (instead of velocity).", AT(wind.speed)},
    {"from", K::quantity, Dim::angle, {}, O::count_, "",
     "Direction the wind blows from, from +x toward +z: 0 headwind, 90 from the right.", AT(wind.from)},
    {"layers", K::object_array, Dim::none, {}, O::wind_layer, "",
     "Wind by altitude: each layer from its altitude up to the next.", AT(wind.layers)},
    {"segments", K::object_array, Dim::none, {}, O::wind_segment, "",
     "Wind by downrange distance: each segment up to its until (not with layers).", AT(wind.segments)},
};

inline constexpr ScenarioKey kWindLayer[] = {
    {"altitude", K::quantity, Dim::length, {}, O::count_, "", "Altitude where the layer starts.", ITEM(wind.layers, altitude)},
    {"velocity", K::vector3, Dim::speed, {}, O::count_, "", "[wx, wy, wz].", ITEM(wind.layers, velocity)},
    {"speed", K::quantity, Dim::speed, {}, O::count_, "", "Horizontal wind speed, with from.", ITEM(wind.layers, speed)},
    {"from", K::quantity, Dim::angle, {}, O::count_, "", "Direction the wind blows from.", ITEM(wind.layers, from)},
};

inline constexpr ScenarioKey kWindSegment[] = {
    {"until", K::quantity, Dim::length, {}, O::count_, "the end (last segment only)",
     "Downrange distance from the launch point where the segment ends.", ITEM(wind.segments, until)},
    {"velocity", K::vector3, Dim::speed, {}, O::count_, "", "[wx, wy, wz].", ITEM(wind.segments, velocity)},
    {"speed", K::quantity, Dim::speed, {}, O::count_, "", "Horizontal wind speed, with from.", ITEM(wind.segments, speed)},
    {"from", K::quantity, Dim::angle, {}, O::count_, "", "Direction the wind blows from.", ITEM(wind.segments, from)},
};

inline constexpr ScenarioKey kEarth[] = {
    {"latitude", K::quantity, Dim::angle, {}, O::count_, "required", "Latitude, north positive, -90...90.", AT(earth.latitude)},
    {"azimuth", K::quantity, Dim::angle, {}, O::count_, "required", "Bearing of +x from true north, clockwise.", AT(earth.azimuth)},
    {"rotation", K::quantity, Dim::angular_rate, {}, O::count_, "7.292115e-5 rad/s", "The Earth's rotation rate.", AT(earth.rotation), default_number(7.292115e-5)},
};

inline constexpr ScenarioKey kSpin[] = {
    {"rate", K::quantity, Dim::angular_rate, {}, O::count_, "required", "Spin rate, signed, right-handed about axis.", AT(spin.rate)},
    {"axis", K::vector3, Dim::none, {}, O::count_, "[0, 0, 1]", "Spin axis, any non-zero length.", AT(spin.axis)},
    {"model", K::word, Dim::none, kSpinModels, O::count_, "required", "Lift model.", AT(spin.model)},
    {"cl", K::quantity, Dim::none, {}, O::count_, "", "Constant lift coefficient (> 0), with model \"cl\" only.", AT(spin.cl)},
    {"decay_time", K::quantity, Dim::time, {}, O::count_, "no decay", "e-folding time of the spin rate (> 0).", AT(spin.decay_time)},
    {"use_model_cd", K::boolean, Dim::none, {}, O::count_, "true",
     "nathan/ferguson: false keeps drag.cd instead of the model's C_D fit.", AT(spin.use_model_cd), default_flag(true)},
};

inline constexpr ScenarioKey kSolver[] = {
    {"method", K::word, Dim::none, kMethods, O::count_, "dop853", "Integration method.", AT(solver.method), default_word("dop853")},
    {"rtol", K::quantity, Dim::none, {}, O::count_, "1e-11", "Relative tolerance of each step (adaptive).", AT(solver.rtol), default_number(1e-11)},
    {"atol", K::quantity, Dim::none, {}, O::count_, "1e-11", "Absolute tolerance, in SI units of each state (adaptive).", AT(solver.atol), default_number(1e-11)},
    {"dt", K::quantity, Dim::time, {}, O::count_, "1 ms", "Fixed step of rk4 and euler.", AT(solver.dt), default_number(1e-3)},
    {"max_time", K::quantity, Dim::time, {}, O::count_, "from the problem", "The run ends with status max_time here.", AT(solver.max_time)},
    {"max_steps", K::whole, Dim::none, {}, O::count_, "10^6 (adaptive), twice max_time/dt (fixed step)",
     "The run ends with status max_steps after this many steps.", AT(solver.max_steps)},
    {"min_step", K::quantity, Dim::time, {}, O::count_, "1e-12 s", "An adaptive run ends with step_underflow below this.", AT(solver.min_step), default_number(1e-12)},
    {"initial_step", K::quantity, Dim::time, {}, O::count_, "0 (chosen)", "First step of an adaptive run.", AT(solver.initial_step), default_number(0.0)},
    {"numeric", K::boolean, Dim::none, {}, O::count_, "false", "true integrates even where the closed form applies.", AT(solver.numeric), default_flag(false)},
};

inline constexpr ScenarioKey kOutput[] = {
    {"interval", K::quantity, Dim::time, {}, O::count_, "a 1-2-5 step giving 100-250 rows over the flight time without drag",
     "Time between trajectory rows.", AT(output_interval)},
};

inline constexpr ScenarioKey kRocket[] = {
    {"motor", K::text, Dim::none, {}, O::count_, "",
     "RASP .eng or RockSim .rse thrust curve file, relative to the scenario file (--set: the current directory), then TRAJ_DATA_PATH, then share/traj/data.", nullptr, {}, &detail::read_rocket_motor},
    {"initial_mass", K::quantity, Dim::mass, {}, O::count_, "", "Instead of body.mass: the mass at ignition.", AT(rocket.initial_mass)},
    {"propellant_mass", K::quantity, Dim::mass, {}, O::count_, "", "Propellant (body.mass is then the dry mass).", AT(rocket.own.propellant_mass)},
    {"burn_rate", K::quantity, Dim::mass_rate, {}, O::count_, "", "Mass burned per time (> 0).", AT(rocket.own.burn_rate)},
    {"exhaust_velocity", K::quantity, Dim::speed, {}, O::count_, "", "Exhaust speed relative to the rocket (> 0).", AT(rocket.own.exhaust_velocity)},
    {"isp", K::quantity, Dim::time, {}, O::count_, "", "Specific impulse, instead of exhaust_velocity.", AT(rocket.own.isp)},
    {"burn_time", K::quantity, Dim::time, {}, O::count_, "propellant_mass / burn_rate", "Burn duration.", AT(rocket.own.burn_time)},
    {"rail_length", K::quantity, Dim::length, {}, O::count_, "1 m (a launch rod, OpenRocket's default)",
     "Launch guide length along the launch direction.", AT(rocket.rail_length), default_number(1.0)},
    {"wait_for_liftoff", K::boolean, Dim::none, {}, O::count_, "true",
     "true: sit on the pad until the thrust exceeds the weight.", AT(rocket.wait_for_liftoff), default_flag(true)},
    {"delay", K::quantity, Dim::time, {}, O::count_, "none", "Ejection charge delay after (the last) burnout.", AT(rocket.delay)},
    {"stages", K::object_array, Dim::none, {}, O::rocket_stage, "", "Stages from the bottom up.", AT(rocket.stages), {}, &detail::read_stages},
    {"track_spent_stages", K::boolean, Dim::none, {}, O::count_, "false", "true: fly each dropped stage to the ground.", AT(rocket.track_spent_stages), default_flag(false)},
    {"thrust_scale", K::quantity, Dim::none, {}, O::count_, "1", "Multiplies every stage's thrust.", AT(rocket.thrust_scale), default_number(1.0)},
};

inline constexpr ScenarioKey kStage[] = {
    {"motor", K::text, Dim::none, {}, O::count_, "", "Thrust curve file, as rocket.motor.", nullptr, {}, &detail::read_stage_motor},
    {"propellant_mass", K::quantity, Dim::mass, {}, O::count_, "", "Propellant of a constant burn.", ITEM(rocket.stages, propellant_mass)},
    {"burn_rate", K::quantity, Dim::mass_rate, {}, O::count_, "", "Mass burned per time (> 0).", ITEM(rocket.stages, burn_rate)},
    {"exhaust_velocity", K::quantity, Dim::speed, {}, O::count_, "", "Exhaust speed relative to the rocket (> 0).", ITEM(rocket.stages, exhaust_velocity)},
    {"isp", K::quantity, Dim::time, {}, O::count_, "", "Specific impulse, instead of exhaust_velocity.", ITEM(rocket.stages, isp)},
    {"burn_time", K::quantity, Dim::time, {}, O::count_, "propellant_mass / burn_rate", "Burn duration.", ITEM(rocket.stages, burn_time)},
    {"dry_mass", K::quantity, Dim::mass, {}, O::count_, "0", "The stage's airframe, dropped with it.", ITEM(rocket.stages, dry_mass), default_number(0.0)},
    {"ignition_delay", K::quantity, Dim::time, {}, O::count_, "0",
     "Time from the previous stage's burnout to ignition (not on the first stage).", ITEM(rocket.stages, ignition_delay), default_number(0.0)},
};

inline constexpr ScenarioKey kMassRate[] = {
    {"rate", K::quantity, Dim::mass_rate, {}, O::count_, "required", "dm/dt, constant, non-zero: > 0 gathers.", AT(mass_rate.rate)},
    {"min_mass", K::quantity, Dim::mass, {}, O::count_, "", "When shedding: the mass stops falling here.", AT(mass_rate.min_mass)},
    {"max_mass", K::quantity, Dim::mass, {}, O::count_, "", "When gathering: the mass stops growing here.", AT(mass_rate.max_mass)},
    {"duration", K::quantity, Dim::time, {}, O::count_, "", "The rate stops after this time.", AT(mass_rate.duration)},
};

inline constexpr ScenarioKey kRecovery[] = {
    {"name", K::text, Dim::none, {}, O::count_, "\"1\", \"2\", ...", "The device's name, unique.", ITEM(recovery, name)},
    {"cd", K::quantity, Dim::none, {}, O::count_, "required", "Drag coefficient on the device's area (> 0).", ITEM(recovery, cd)},
    {"diameter", K::quantity, Dim::length, {}, O::count_, "", "Nominal canopy diameter (or give area).", ITEM(recovery, diameter)},
    {"area", K::quantity, Dim::area, {}, O::count_, "", "Canopy area (or give diameter).", ITEM(recovery, area)},
    {"deploy", K::word_or_object, Dim::none, kDeployEvents, O::deploy, "required",
     "When it opens: \"apogee\", \"ejection\", or an object with event, altitude or time.", kDeployForm, {}, &detail::read_deploy},
    {"inflation_time", K::quantity, Dim::time, {}, O::count_, "0", "Time over which the drag ramps up.", ITEM(recovery, inflation_time), default_number(0.0)},
    {"replaces_body_drag", K::boolean, Dim::none, {}, O::count_, "false",
     "true: the body's drag ramps down as the device opens.", ITEM(recovery, replaces_body_drag), default_flag(false)},
};

inline constexpr ScenarioKey kDeploy[] = {
    {"event", K::word, Dim::none, kDeployEvents, O::count_, "", "Deploy at this event."},
    {"altitude", K::quantity, Dim::length, {}, O::count_, "", "Deploy descending through this altitude.", kDeployAltitude},
    {"time", K::quantity, Dim::time, {}, O::count_, "", "Deploy at this time.", kDeployTime},
    {"delay", K::quantity, Dim::time, {}, O::count_, "0", "Time after the trigger.", kDeployDelay, default_number(0.0)},
};

inline constexpr auto kRootNames = names_of(kRoot);
inline constexpr auto kBodyNames = names_of(kBody);
inline constexpr auto kLaunchNames = names_of(kLaunch);
inline constexpr auto kTargetNames = names_of(kTarget);
inline constexpr auto kDragNames = names_of(kDrag);
inline constexpr auto kAtmosphereNames = names_of(kAtmosphere);
inline constexpr auto kWindNames = names_of(kWind);
inline constexpr auto kWindLayerNames = names_of(kWindLayer);
inline constexpr auto kWindSegmentNames = names_of(kWindSegment);
inline constexpr auto kEarthNames = names_of(kEarth);
inline constexpr auto kSpinNames = names_of(kSpin);
inline constexpr auto kSolverNames = names_of(kSolver);
inline constexpr auto kOutputNames = names_of(kOutput);
inline constexpr auto kRocketNames = names_of(kRocket);
inline constexpr auto kStageNames = names_of(kStage);
inline constexpr auto kMassRateNames = names_of(kMassRate);
inline constexpr auto kRecoveryNames = names_of(kRecovery);
inline constexpr auto kDeployNames = names_of(kDeploy);

// In ScenarioObjectId order.
inline constexpr ScenarioObject kObjects[] = {
    {O::root, "", "One scenario.", kRoot, kRootNames},
    {O::body, "body", "The projectile.", kBody, kBodyNames},
    {O::launch, "launch", "The launch.", kLaunch, kLaunchNames},
    {O::target, "target", "The impact plane and the target plane.", kTarget, kTargetNames},
    {O::drag, "drag", "Air drag: exactly one of linear, cd, cd_table, model.", kDrag, kDragNames},
    {O::atmosphere, "atmosphere", "The air.", kAtmosphere, kAtmosphereNames},
    {O::wind, "wind", "Wind: velocity or speed/from, and layers or segments.", kWind, kWindNames},
    {O::wind_layer, "wind.layers[]", "A wind layer: velocity or speed/from.", kWindLayer, kWindLayerNames},
    {O::wind_segment, "wind.segments[]", "A wind segment: velocity or speed/from.", kWindSegment, kWindSegmentNames},
    {O::earth, "earth", "The Earth's rotation.", kEarth, kEarthNames},
    {O::spin, "spin", "Spin and Magnus lift.", kSpin, kSpinNames},
    {O::solver, "solver", "The integrator.", kSolver, kSolverNames},
    {O::output, "output", "Trajectory output.", kOutput, kOutputNames},
    {O::rocket, "rocket", "Thrust.", kRocket, kRocketNames},
    {O::rocket_stage, "rocket.stages[]", "A stage: a motor file or a constant burn.", kStage, kStageNames},
    {O::mass_rate, "mass_rate", "Constant mass change.", kMassRate, kMassRateNames},
    {O::recovery, "recovery[]", "A recovery device.", kRecovery, kRecoveryNames},
    {O::deploy, "recovery[].deploy", "Deployment: exactly one of event, altitude, time.", kDeploy, kDeployNames},
};
static_assert(std::size(kObjects) == static_cast<std::size_t>(O::count_));


#undef AT
#undef ITEM

// An array index in a dotted path: digits (fewer than 9), or N.
constexpr bool is_index(std::string_view part) {
  if (part == "N") return true;
  if (part.empty() || part.size() >= 9) return false;
  return part.find_first_not_of("0123456789") == std::string_view::npos;
}

constexpr bool nested(const ScenarioKey& k) {
  return k.kind == KeyKind::object || k.kind == KeyKind::object_array || k.kind == KeyKind::vector3_or_object ||
         k.kind == KeyKind::word_or_object;
}

// The row a dotted path names ("launch.speed", "wind.layers.N.altitude"), or nullptr.
// (No address is compared with nullptr before the end: under
// -fsanitize=undefined GCC 12 cannot evaluate such a comparison in a constant
// expression, and key() below is consteval.)
struct KeyFound {
  const ScenarioKey* key = nullptr;
  bool found = false;
};
constexpr KeyFound walk_key(std::string_view dotted_path) {
  std::size_t object = 0;   // index into kObjects of the object being walked
  bool in_object = true;    // false past a key that holds no object
  const ScenarioKey* key = nullptr;
  bool found = false;
  bool want_index = false;  // after an array of objects
  for (std::size_t start = 0; start <= dotted_path.size();) {
    std::size_t dot = dotted_path.find('.', start);
    if (dot == std::string_view::npos) dot = dotted_path.size();
    const std::string_view part = dotted_path.substr(start, dot - start);
    start = dot + 1;
    if (want_index) {
      if (!is_index(part)) return {};
      want_index = false;
      continue;
    }
    if (!in_object) return {};
    found = false;
    for (const ScenarioKey& k : kObjects[object].keys) {
      if (k.name == part) {
        key = &k;
        found = true;
      }
    }
    if (!found) return {};
    in_object = nested(*key);
    if (in_object) object = static_cast<std::size_t>(key->object);
    want_index = key->kind == KeyKind::object_array;
  }
  if (want_index || !found) return {};
  return {key, true};
}
constexpr const ScenarioKey* find_key(std::string_view dotted_path) {
  const KeyFound f = walk_key(dotted_path);
  return f.found ? f.key : nullptr;
}

}  // namespace traj::io::detail::keys

namespace traj::io::detail {

// The row of a path, found when the code compiles: a path the table lacks
// does not compile ("call to consteval function is not a constant expression").
consteval const ScenarioKey& key(std::string_view dotted_path) {
  const keys::KeyFound f = keys::walk_key(dotted_path);
  if (!f.found) throw "no such scenario key";
  return *f.key;
}

// A key's typed default in SI, for a scenario in units `u`.
inline double default_si(const ScenarioKey& k, UnitSystem u) {
  if (k.init.kind == KeyDefault::Kind::by_units && u == UnitSystem::english) return to_si(k.init.english, k.dim, u);
  return k.init.si;
}
// The value given, or the key's default.
inline double or_default(const OptD& given, const ScenarioKey& k, UnitSystem u = UnitSystem::si) {
  return given ? *given : default_si(k, u);
}
inline bool or_default(const std::optional<bool>& given, const ScenarioKey& k) { return given.value_or(k.init.flag); }
inline std::string or_default(const std::optional<std::string>& given, const ScenarioKey& k) {
  return given ? *given : std::string(k.init.word);
}

}  // namespace traj::io::detail
