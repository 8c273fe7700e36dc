// The table of scenario keys (traj/io/scenario_keys.hpp). Each object's keys
// are in the order the parser lists them in its "expected one of" message.
#include "traj/io/scenario_keys.hpp"

#include <array>
#include <charconv>

namespace traj::io {

namespace {

using K = KeyKind;
using O = ScenarioObjectId;

template <std::size_t N>
constexpr std::array<std::string_view, N> names_of(const ScenarioKey (&keys)[N]) {
  std::array<std::string_view, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = keys[i].name;
  return out;
}

constexpr std::string_view kUnits[] = {"si", "english", "SI", "English"};
constexpr std::string_view kCases[] = {"same_level", "target_higher", "target_lower", "dropped"};
constexpr std::string_view kTwistDirections[] = {"right", "left"};
constexpr std::string_view kSmoothSphere[] = {"smooth_sphere"};
constexpr std::string_view kDragModels[] = {"G1", "G2", "G5", "G6", "G7", "G8", "GI", "GS", "RA4"};
constexpr std::string_view kAtmosphereModels[] = {"constant", "isa"};
constexpr std::string_view kSpinModels[] = {"kutta_sphere", "kutta_cylinder", "cl", "nathan", "sawicki", "ferguson"};
constexpr std::string_view kMethods[] = {"dop853", "dopri5", "rk4", "euler"};
constexpr std::string_view kDeployEvents[] = {"apogee", "ejection"};

constexpr ScenarioKey kRoot[] = {
    {"name", K::text, Dim::none, {}, O::count_, "scenario1, scenario2, ... (the position in the batch)",
     "Label carried into every output."},
    {"units", K::word, Dim::none, kUnits, O::count_, "si",
     "Unit system of bare numbers in the scenario and of every number printed."},
    {"case", K::word, Dim::none, kCases, O::count_, "from the heights",
     "Optional check of the launch case; an error if the heights say otherwise."},
    {"gravity", K::quantity, Dim::acceleration, {}, O::count_, "9.8 m/s^2 (SI), 32.2 ft/s^2 (English)",
     "Acceleration of gravity, along -y."},
    {"body", K::object, Dim::none, {}, O::body, "", "The projectile: mass, size, rifling twist."},
    {"launch", K::object, Dim::none, {}, O::launch, "", "Launch point, speed and direction; sight line and zero."},
    {"target", K::object, Dim::none, {}, O::target, "", "The flat impact plane."},
    {"drag", K::object, Dim::none, {}, O::drag, "none (vacuum)",
     "Air drag: exactly one of linear, cd, cd_table, model."},
    {"atmosphere", K::object, Dim::none, {}, O::atmosphere, "", "The air: density, viscosity, temperature, ISA."},
    {"wind", K::vector3_or_object, Dim::speed, {}, O::wind, "none",
     "Wind: [wx, wy, wz], or an object with velocity or speed/from, layers by altitude or segments by distance."},
    {"spin", K::object, Dim::none, {}, O::spin, "none", "Spin and Magnus lift."},
    {"solver", K::object, Dim::none, {}, O::solver, "", "The integrator and its limits."},
    {"output", K::object, Dim::none, {}, O::output, "", "Trajectory output."},
    {"rocket", K::object, Dim::none, {}, O::rocket, "none", "Thrust: a motor file or a constant burn; stages."},
    {"mass_rate", K::object, Dim::none, {}, O::mass_rate, "none", "A constant rate of mass gain or loss."},
    {"recovery", K::object_array, Dim::none, {}, O::recovery, "none",
     "Recovery devices (parachutes, streamers), each deployed by an event."},
    {"earth", K::object, Dim::none, {}, O::earth, "none", "The Earth's rotation (Coriolis)."},
};

constexpr ScenarioKey kBody[] = {
    {"mass", K::quantity, Dim::mass, {}, O::count_, "1 kg", "Mass (or give weight)."},
    {"weight", K::quantity, Dim::force, {}, O::count_, "", "Weight instead of mass: mass = weight / g."},
    {"diameter", K::quantity, Dim::length, {}, O::count_, "", "Reference diameter (drag area and Reynolds length)."},
    {"radius", K::quantity, Dim::length, {}, O::count_, "", "Reference radius, instead of diameter."},
    {"area", K::quantity, Dim::area, {}, O::count_, "the circle of the diameter", "Reference (drag) area."},
    {"length", K::quantity, Dim::length, {}, O::count_, "", "Bullet length, for the stability factor."},
    {"twist", K::quantity, Dim::length, {}, O::count_, "none",
     "Rifling twist, length per turn (\"1:10 in\" or \"10 in\"): stability factor and spin drift."},
    {"twist_direction", K::word, Dim::none, kTwistDirections, O::count_, "right", "Hand of the rifling twist."},
};

constexpr ScenarioKey kLaunch[] = {
    {"speed", K::quantity, Dim::speed, {}, O::count_, "", "Launch speed (>= 0)."},
    {"angle", K::quantity, Dim::angle, {}, O::count_, "0 (90 for a rocket)", "Elevation, -90...90."},
    {"azimuth", K::quantity, Dim::angle, {}, O::count_, "0", "Direction from +x toward +z."},
    {"height", K::quantity, Dim::length, {}, O::count_, "0", "Launch altitude above the ground (>= 0)."},
    {"velocity", K::vector3, Dim::speed, {}, O::count_, "", "[vx, vy, vz] instead of speed/angle/azimuth."},
    {"x", K::quantity, Dim::length, {}, O::count_, "0", "Horizontal launch position along x."},
    {"z", K::quantity, Dim::length, {}, O::count_, "0", "Horizontal launch position along z."},
    {"zero", K::quantity, Dim::length, {}, O::count_, "",
     "Instead of angle: the elevation that crosses the line of sight this far downrange."},
    {"sight_height", K::quantity, Dim::length, {}, O::count_, "0", "Line of sight above the bore at the muzzle."},
    {"look_angle", K::quantity, Dim::angle, {}, O::count_, "0", "Line of sight's angle above the horizontal."},
};

constexpr ScenarioKey kTarget[] = {
    {"height", K::quantity, Dim::length, {}, O::count_, "0", "Altitude of the flat impact plane (>= 0)."},
};

constexpr ScenarioKey kDrag[] = {
    {"linear", K::quantity, Dim::mass_rate, {}, O::count_, "", "Linear drag F = -k v_rel: k."},
    {"cd", K::quantity_or_word, Dim::none, kSmoothSphere, O::count_, "",
     "Constant drag coefficient, or \"smooth_sphere\" for C_d(Re) of a smooth sphere."},
    {"cd_table", K::text, Dim::none, {}, O::count_, "",
     "CSV file of C_d against Re or Mach, relative to the scenario file."},
    {"model", K::word, Dim::none, kDragModels, O::count_, "", "A standard drag function (any letter case).", true},
    {"bc", K::quantity, Dim::areal_density, {}, O::count_, "", "Ballistic coefficient of the standard drag function."},
    {"form_factor", K::quantity, Dim::none, {}, O::count_, "", "Form factor instead of bc (with body mass and diameter)."},
    {"cd_scale", K::quantity, Dim::none, {}, O::count_, "1", "Multiplies the body's C_D (> 0)."},
};

constexpr ScenarioKey kAtmosphere[] = {
    {"model", K::word, Dim::none, kAtmosphereModels, O::count_, "constant",
     "Constant air, or the 1976 US Standard Atmosphere."},
    {"density", K::quantity, Dim::density, {}, O::count_, "1.225 kg/m^3 (SI), 0.00237 slug/ft^3 (English)",
     "Constant air density."},
    {"viscosity", K::quantity, Dim::dynamic_viscosity, {}, O::count_, "1.7894e-5 Pa s", "Dynamic viscosity."},
    {"kinematic_viscosity", K::quantity, Dim::kinematic_viscosity, {}, O::count_, "",
     "Kinematic viscosity, instead of viscosity."},
    {"site_altitude", K::quantity, Dim::length, {}, O::count_, "0", "(isa) altitude of the ground above sea level."},
    {"temperature_offset", K::quantity, Dim::temperature_delta, {}, O::count_, "0",
     "(isa) added to the standard temperature."},
    {"temperature", K::quantity, Dim::temperature, {}, O::count_, "15 degC (59 degF)",
     "(constant) air temperature: speed of sound, viscosity."},
    {"pressure", K::quantity, Dim::pressure, {}, O::count_, "",
     "(constant) station pressure: the density of moist air."},
    {"humidity", K::quantity, Dim::fraction, {}, O::count_, "0", "(constant) relative humidity, 0-1 or \"50 %\"."},
};

constexpr ScenarioKey kWind[] = {
    {"velocity", K::vector3, Dim::speed, {}, O::count_, "", "[wx, wy, wz]."},
    {"speed", K::quantity, Dim::speed, {}, O::count_, "", "Horizontal wind speed, with from (instead of velocity)."},
    {"from", K::quantity, Dim::angle, {}, O::count_, "",
     "Direction the wind blows from, from +x toward +z: 0 headwind, 90 from the right."},
    {"layers", K::object_array, Dim::none, {}, O::wind_layer, "",
     "Wind by altitude: each layer from its altitude up to the next."},
    {"segments", K::object_array, Dim::none, {}, O::wind_segment, "",
     "Wind by downrange distance: each segment up to its until (not with layers)."},
};

constexpr ScenarioKey kWindLayer[] = {
    {"altitude", K::quantity, Dim::length, {}, O::count_, "", "Altitude where the layer starts."},
    {"velocity", K::vector3, Dim::speed, {}, O::count_, "", "[wx, wy, wz]."},
    {"speed", K::quantity, Dim::speed, {}, O::count_, "", "Horizontal wind speed, with from."},
    {"from", K::quantity, Dim::angle, {}, O::count_, "", "Direction the wind blows from."},
};

constexpr ScenarioKey kWindSegment[] = {
    {"until", K::quantity, Dim::length, {}, O::count_, "the end (last segment only)",
     "Downrange distance from the launch point where the segment ends."},
    {"velocity", K::vector3, Dim::speed, {}, O::count_, "", "[wx, wy, wz]."},
    {"speed", K::quantity, Dim::speed, {}, O::count_, "", "Horizontal wind speed, with from."},
    {"from", K::quantity, Dim::angle, {}, O::count_, "", "Direction the wind blows from."},
};

constexpr ScenarioKey kEarth[] = {
    {"latitude", K::quantity, Dim::angle, {}, O::count_, "required", "Latitude, north positive, -90...90."},
    {"azimuth", K::quantity, Dim::angle, {}, O::count_, "required", "Bearing of +x from true north, clockwise."},
    {"rotation", K::quantity, Dim::angular_rate, {}, O::count_, "7.292115e-5 rad/s", "The Earth's rotation rate."},
};

constexpr ScenarioKey kSpin[] = {
    {"rate", K::quantity, Dim::angular_rate, {}, O::count_, "required", "Spin rate, signed, right-handed about axis."},
    {"axis", K::vector3, Dim::none, {}, O::count_, "[0, 0, 1]", "Spin axis, any non-zero length."},
    {"model", K::word, Dim::none, kSpinModels, O::count_, "required", "Lift model."},
    {"cl", K::quantity, Dim::none, {}, O::count_, "", "Constant lift coefficient (> 0), with model \"cl\" only."},
    {"decay_time", K::quantity, Dim::time, {}, O::count_, "no decay", "e-folding time of the spin rate (> 0)."},
    {"use_model_cd", K::boolean, Dim::none, {}, O::count_, "true",
     "nathan/ferguson: false keeps drag.cd instead of the model's C_D fit."},
};

constexpr ScenarioKey kSolver[] = {
    {"method", K::word, Dim::none, kMethods, O::count_, "dop853", "Integration method."},
    {"rtol", K::quantity, Dim::none, {}, O::count_, "1e-11", "Relative tolerance of each step (adaptive)."},
    {"atol", K::quantity, Dim::none, {}, O::count_, "1e-11", "Absolute tolerance, in SI units of each state (adaptive)."},
    {"dt", K::quantity, Dim::time, {}, O::count_, "1 ms", "Fixed step of rk4 and euler."},
    {"max_time", K::quantity, Dim::time, {}, O::count_, "from the problem", "The run ends with status max_time here."},
    {"max_steps", K::whole, Dim::none, {}, O::count_, "10^6 (adaptive), twice max_time/dt (fixed step)",
     "The run ends with status max_steps after this many steps."},
    {"min_step", K::quantity, Dim::time, {}, O::count_, "1e-12 s", "An adaptive run ends with step_underflow below this."},
    {"initial_step", K::quantity, Dim::time, {}, O::count_, "0 (chosen)", "First step of an adaptive run."},
    {"numeric", K::boolean, Dim::none, {}, O::count_, "false", "true integrates even where the closed form applies."},
};

constexpr ScenarioKey kOutput[] = {
    {"interval", K::quantity, Dim::time, {}, O::count_, "a 1-2-5 step giving 100-250 rows",
     "Time between trajectory rows."},
};

constexpr ScenarioKey kRocket[] = {
    {"motor", K::text, Dim::none, {}, O::count_, "",
     "RASP .eng or RockSim .rse thrust curve file, relative to the scenario file."},
    {"initial_mass", K::quantity, Dim::mass, {}, O::count_, "", "Instead of body.mass: the mass at ignition."},
    {"propellant_mass", K::quantity, Dim::mass, {}, O::count_, "", "Propellant (body.mass is then the dry mass)."},
    {"burn_rate", K::quantity, Dim::mass_rate, {}, O::count_, "", "Mass burned per time (> 0)."},
    {"exhaust_velocity", K::quantity, Dim::speed, {}, O::count_, "", "Exhaust speed relative to the rocket (> 0)."},
    {"isp", K::quantity, Dim::time, {}, O::count_, "", "Specific impulse, instead of exhaust_velocity."},
    {"burn_time", K::quantity, Dim::time, {}, O::count_, "propellant_mass / burn_rate", "Burn duration."},
    {"rail_length", K::quantity, Dim::length, {}, O::count_, "", "Launch guide length along the launch direction."},
    {"wait_for_liftoff", K::boolean, Dim::none, {}, O::count_, "false",
     "true: sit on the pad until the thrust exceeds the weight."},
    {"delay", K::quantity, Dim::time, {}, O::count_, "none", "Ejection charge delay after (the last) burnout."},
    {"stages", K::object_array, Dim::none, {}, O::rocket_stage, "", "Stages from the bottom up."},
    {"track_spent_stages", K::boolean, Dim::none, {}, O::count_, "false", "true: fly each dropped stage to the ground."},
    {"thrust_scale", K::quantity, Dim::none, {}, O::count_, "1", "Multiplies every stage's thrust."},
};

constexpr ScenarioKey kStage[] = {
    {"motor", K::text, Dim::none, {}, O::count_, "", "Thrust curve file, as rocket.motor."},
    {"propellant_mass", K::quantity, Dim::mass, {}, O::count_, "", "Propellant of a constant burn."},
    {"burn_rate", K::quantity, Dim::mass_rate, {}, O::count_, "", "Mass burned per time (> 0)."},
    {"exhaust_velocity", K::quantity, Dim::speed, {}, O::count_, "", "Exhaust speed relative to the rocket (> 0)."},
    {"isp", K::quantity, Dim::time, {}, O::count_, "", "Specific impulse, instead of exhaust_velocity."},
    {"burn_time", K::quantity, Dim::time, {}, O::count_, "propellant_mass / burn_rate", "Burn duration."},
    {"dry_mass", K::quantity, Dim::mass, {}, O::count_, "0", "The stage's airframe, dropped with it."},
    {"ignition_delay", K::quantity, Dim::time, {}, O::count_, "0",
     "Time from the previous stage's burnout to ignition (not on the first stage)."},
};

constexpr ScenarioKey kMassRate[] = {
    {"rate", K::quantity, Dim::mass_rate, {}, O::count_, "required", "dm/dt, constant, non-zero: > 0 gathers."},
    {"min_mass", K::quantity, Dim::mass, {}, O::count_, "", "When shedding: the mass stops falling here."},
    {"max_mass", K::quantity, Dim::mass, {}, O::count_, "", "When gathering: the mass stops growing here."},
    {"duration", K::quantity, Dim::time, {}, O::count_, "", "The rate stops after this time."},
};

constexpr ScenarioKey kRecovery[] = {
    {"name", K::text, Dim::none, {}, O::count_, "\"1\", \"2\", ...", "The device's name, unique."},
    {"cd", K::quantity, Dim::none, {}, O::count_, "required", "Drag coefficient on the device's area (> 0)."},
    {"diameter", K::quantity, Dim::length, {}, O::count_, "", "Nominal canopy diameter (or give area)."},
    {"area", K::quantity, Dim::area, {}, O::count_, "", "Canopy area (or give diameter)."},
    {"deploy", K::word_or_object, Dim::none, kDeployEvents, O::deploy, "required",
     "When it opens: \"apogee\", \"ejection\", or an object with event, altitude or time."},
    {"inflation_time", K::quantity, Dim::time, {}, O::count_, "0", "Time over which the drag ramps up."},
    {"replaces_body_drag", K::boolean, Dim::none, {}, O::count_, "false",
     "true: the body's drag ramps down as the device opens."},
};

constexpr ScenarioKey kDeploy[] = {
    {"event", K::word, Dim::none, kDeployEvents, O::count_, "", "Deploy at this event."},
    {"altitude", K::quantity, Dim::length, {}, O::count_, "", "Deploy descending through this altitude."},
    {"time", K::quantity, Dim::time, {}, O::count_, "", "Deploy at this time."},
    {"delay", K::quantity, Dim::time, {}, O::count_, "0", "Time after the trigger."},
};

constexpr auto kRootNames = names_of(kRoot);
constexpr auto kBodyNames = names_of(kBody);
constexpr auto kLaunchNames = names_of(kLaunch);
constexpr auto kTargetNames = names_of(kTarget);
constexpr auto kDragNames = names_of(kDrag);
constexpr auto kAtmosphereNames = names_of(kAtmosphere);
constexpr auto kWindNames = names_of(kWind);
constexpr auto kWindLayerNames = names_of(kWindLayer);
constexpr auto kWindSegmentNames = names_of(kWindSegment);
constexpr auto kEarthNames = names_of(kEarth);
constexpr auto kSpinNames = names_of(kSpin);
constexpr auto kSolverNames = names_of(kSolver);
constexpr auto kOutputNames = names_of(kOutput);
constexpr auto kRocketNames = names_of(kRocket);
constexpr auto kStageNames = names_of(kStage);
constexpr auto kMassRateNames = names_of(kMassRate);
constexpr auto kRecoveryNames = names_of(kRecovery);
constexpr auto kDeployNames = names_of(kDeploy);

// In ScenarioObjectId order.
const ScenarioObject kObjects[] = {
    {O::root, "", "One scenario.", kRoot, kRootNames},
    {O::body, "body", "The projectile.", kBody, kBodyNames},
    {O::launch, "launch", "The launch.", kLaunch, kLaunchNames},
    {O::target, "target", "The impact plane.", kTarget, kTargetNames},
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

bool is_index(std::string_view part) {
  if (part == "N") return true;
  if (part.empty() || part.size() >= 9) return false;
  return part.find_first_not_of("0123456789") == std::string_view::npos;
}

void add_paths(const ScenarioObject& o, const std::string& prefix, std::vector<std::string>& out) {
  for (const ScenarioKey& k : o.keys) {
    const std::string p = prefix.empty() ? std::string(k.name) : prefix + "." + std::string(k.name);
    switch (k.kind) {
      case KeyKind::object: add_paths(scenario_object(k.object), p, out); break;
      case KeyKind::object_array: add_paths(scenario_object(k.object), p + ".0", out); break;
      case KeyKind::vector3_or_object:
      case KeyKind::word_or_object:
        out.push_back(p);
        add_paths(scenario_object(k.object), p, out);
        break;
      default: out.push_back(p);
    }
  }
}

}  // namespace

const ScenarioObject& scenario_object(ScenarioObjectId id) { return kObjects[static_cast<std::size_t>(id)]; }

std::span<const ScenarioObject> scenario_objects() { return kObjects; }

const ScenarioKey* find_scenario_key(std::string_view dotted_path) {
  const ScenarioObject* o = &scenario_object(O::root);
  const ScenarioKey* key = nullptr;
  bool want_index = false;  // after an array of objects
  for (std::size_t start = 0; start <= dotted_path.size();) {
    std::size_t dot = dotted_path.find('.', start);
    if (dot == std::string_view::npos) dot = dotted_path.size();
    const std::string_view part = dotted_path.substr(start, dot - start);
    start = dot + 1;
    if (want_index) {
      if (!is_index(part)) return nullptr;
      want_index = false;
      continue;
    }
    if (!o) return nullptr;
    key = nullptr;
    for (const ScenarioKey& k : o->keys)
      if (k.name == part) key = &k;
    if (!key) return nullptr;
    const bool nested = key->kind == KeyKind::object || key->kind == KeyKind::object_array ||
                        key->kind == KeyKind::vector3_or_object || key->kind == KeyKind::word_or_object;
    o = nested ? &scenario_object(key->object) : nullptr;
    want_index = key->kind == KeyKind::object_array;
  }
  return want_index ? nullptr : key;
}

std::vector<std::string> scenario_key_paths() {
  std::vector<std::string> out;
  add_paths(scenario_object(O::root), "", out);
  return out;
}

}  // namespace traj::io
