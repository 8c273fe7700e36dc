// The table of scenario keys (traj/io/scenario_keys.hpp) against the code that
// reads and sets the values: every row has a reader and every number a
// setter, the file and the setter (--vary, sweeps) put a value in the same
// place, derive() takes the rows' typed defaults, and the words (model
// names) the derivation accepts. The parser's key lists are the table
// itself; the bad-input corpus checks their messages.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "scenario_detail.hpp"
#include "scenario_table.hpp"
#include "scenario_values.hpp"
#include "traj/solve.hpp"
#include "traj/io/error.hpp"
#include "traj/io/scenario.hpp"
#include "traj/io/scenario_keys.hpp"
#include "traj/io/tables.hpp"

namespace traj::io {
namespace {

bool is_quantity(const ScenarioKey& k) { return k.kind == KeyKind::quantity || k.kind == KeyKind::quantity_or_word; }

constexpr double kSameValue = 1e-12;  // relative: a default written out in the scenario's units and read back

bool near(double a, double b) {
  return a == b || std::fabs(a - b) <= kSameValue * std::max(std::fabs(a), std::fabs(b));
}

// A document that gives every key of the format at least once (values of the
// right type; read_values checks no relation between keys), every array with
// two elements, recovery[0] deploying by altitude and recovery[1] by time.
constexpr std::string_view kEveryKey = R"({
  "name": "all", "units": "si", "case": "same_level", "gravity": 9.7,
  "body": {"mass": 1.1, "weight": 2.2, "diameter": 0.11, "radius": 0.05, "area": 0.012, "length": 0.3,
           "twist": "1:10 in", "twist_direction": "left"},
  "launch": {"speed": 31, "angle": 0.3, "azimuth": 0.1, "height": 1.5, "velocity": [1, 2, 3], "x": 0.5, "z": 0.25,
             "zero": 90, "sight_height": 0.04, "look_angle": 0.01},
  "target": {"height": 0.7, "distance": 300},
  "drag": {"linear": 0.02, "cd": 0.4, "cd_table": "no_such_table.csv", "model": "G7", "bc": 0.3, "form_factor": 1.05,
           "cd_scale": 1.1},
  "atmosphere": {"model": "constant", "density": 1.1, "viscosity": 1.8e-5, "kinematic_viscosity": 1.5e-5,
                 "site_altitude": 100, "temperature_offset": 3, "temperature": 290, "pressure": 100000,
                 "humidity": 0.3},
  "wind": {"velocity": [1, 0, 2], "speed": 3, "from": 0.5,
           "layers": [{"altitude": 0, "velocity": [1, 0, 0], "speed": 2, "from": 0.2},
                      {"altitude": 100, "velocity": [2, 0, 0], "speed": 4, "from": 0.4}],
           "segments": [{"until": 50, "velocity": [0, 0, 1], "speed": 1, "from": 1},
                        {"until": 90, "velocity": [0, 0, 2], "speed": 2, "from": 2}]},
  "earth": {"latitude": 0.7, "azimuth": 0.2, "rotation": 7e-5},
  "spin": {"rate": 100, "axis": [0, 0, 1], "model": "cl", "cl": 0.2, "decay_time": 5, "use_model_cd": false},
  "solver": {"method": "dopri5", "rtol": 1e-9, "atol": 1e-9, "dt": 0.001, "max_time": 30, "max_steps": 5000,
             "min_step": 1e-11, "initial_step": 0.001, "numeric": true},
  "output": {"interval": 0.05},
  "rocket": {"motor": "no_such_motor.eng", "initial_mass": 2, "propellant_mass": 0.1, "burn_rate": 0.05,
             "exhaust_velocity": 800, "isp": 80, "burn_time": 2, "rail_length": 1.2, "wait_for_liftoff": false,
             "delay": 3, "track_spent_stages": true, "thrust_scale": 1.02,
             "stages": [{"motor": "no_such_motor.eng", "propellant_mass": 0.1, "burn_rate": 0.05,
                         "exhaust_velocity": 700, "isp": 70, "burn_time": 2, "dry_mass": 0.2, "ignition_delay": 0},
                        {"propellant_mass": 0.2, "burn_rate": 0.04, "exhaust_velocity": 600, "isp": 60,
                         "burn_time": 5, "dry_mass": 0.3, "ignition_delay": 1}]},
  "mass_rate": {"rate": -0.01, "min_mass": 0.5, "max_mass": 3, "duration": 10},
  "recovery": [{"name": "drogue", "cd": 1.2, "diameter": 0.3, "area": 0.07,
                "deploy": {"altitude": 200, "delay": 1}, "inflation_time": 0.5, "replaces_body_drag": true},
               {"name": "main", "cd": 1.5, "diameter": 0.9, "area": 0.6,
                "deploy": {"time": 20, "delay": 2}, "inflation_time": 1, "replaces_body_drag": false}]
})";

// Concatenation by append (GCC 12's -Wrestrict misfires on "literal" + std::string).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts) out.append(p);
  return out;
}

detail::ScenarioValues read_doc(const nlohmann::json& doc) { return detail::read_values(doc, "", {"t.json", ""}, 0); }

// Every leaf path of the table, each array element both as 0 and as 1.
std::vector<std::string> every_path() {
  std::vector<std::string> out;
  for (const std::string& p : scenario_key_paths()) {
    out.push_back(p);
    std::string one = p;
    for (std::size_t at; (at = one.find(".0")) != std::string::npos;) one.replace(at, 2, ".1");
    if (one != p) out.push_back(one);
  }
  return out;
}

// The array index in a path ("recovery.1.cd": 1), 0 when it has none.
std::size_t index_in(const std::string& path) { return path.find(".1") != std::string::npos ? 1 : 0; }

// The value a row points at in `v`, as text: the values compared field by field through the rows.
std::string shown(const ScenarioKey& k, detail::ScenarioValues& v, std::size_t i) {
  if (!k.at) return "-";
  const auto opt = [](const auto& o) -> std::string {
    if (!o) return "absent";
    std::ostringstream s;
    s.precision(17);
    if constexpr (std::is_same_v<std::decay_t<decltype(*o)>, Vec3>) s << (*o)[0] << "," << (*o)[1] << "," << (*o)[2];
    else s << *o;
    return s.str();
  };
  return std::visit(
      [&](auto x) -> std::string {
        using T = decltype(x);
        if constexpr (std::is_same_v<T, std::monostate>) return "none";
        else if constexpr (std::is_same_v<T, bool*>) return *x ? "present" : "not present";
        else if constexpr (std::is_same_v<T, detail::NumberOrWord>) return opt(*x.number) + (*x.word ? " word" : "");
        else if constexpr (requires { x->has_value(); }) return opt(*x);
        else return std::to_string(x->size());  // an array: its length
      },
      k.at(v, i).to);
}

// Every row's field in `v`, by path.
std::map<std::string, std::string> fields(detail::ScenarioValues& v) {
  std::map<std::string, std::string> out;
  for (const std::string& p : every_path()) out[p] = shown(*find_scenario_key(p), v, index_in(p));
  return out;
}

TEST(ScenarioKeys, EveryRowHasAReader) {
  // recovery[i].deploy's keys are read with the deploy object (the event is its kind).
  for (const std::string& p : scenario_key_paths()) {
    const ScenarioKey* k = find_scenario_key(p);
    ASSERT_NE(k, nullptr) << p;
    if (p == "recovery.0.deploy.event") continue;
    EXPECT_TRUE(k->at != nullptr || k->read != nullptr) << p << ": no field and no reader";
  }
  // A document of every key reads, and every row's field then holds a value.
  detail::ScenarioValues v = read_doc(nlohmann::json::parse(kEveryKey));
  for (const auto& [path, value] : fields(v)) {
    if (find_scenario_key(path)->at == nullptr) continue;
    EXPECT_NE(value, "absent") << path;
    EXPECT_NE(value, "not present") << path;
  }
}

TEST(ScenarioKeys, EveryNumberHasASetterThatPutsItWhereTheFileDoes) {
  const nlohmann::json doc = nlohmann::json::parse(kEveryKey);
  const detail::ScenarioValues base = read_doc(doc);
  std::vector<std::string> numbers;
  for (const std::string& p : every_path()) {
    const ScenarioKey* k = find_scenario_key(p);
    if (is_quantity(*k)) numbers.push_back(p);
    if (k->kind == KeyKind::vector3) numbers.push_back(p + ".1");
  }
  ASSERT_GT(numbers.size(), 100u);
  std::size_t set = 0;
  for (const std::string& p : numbers) {
    // recovery[0] deploys by altitude, so deploy.time is only set on recovery[1], and the reverse.
    const bool other_trigger = (p == "recovery.0.deploy.time" || p == "recovery.1.deploy.altitude");
    const auto setter = detail::value_setter(base, p);
    if (other_trigger) {
      EXPECT_FALSE(setter.has_value()) << p << ": --set would give the device two triggers";
      continue;
    }
    ASSERT_TRUE(setter.has_value()) << p << ": a number the parser reads, and no setter";
    EXPECT_EQ(setter->dim, *detail::path_dimension(p)) << p;
    // A bare 0.375: the file's route (--set edits the document, the parser reads it) and the
    // setter's, given the value in SI (a bare angle is degrees, a bare bc lb/in^2).
    nlohmann::json edited = doc;
    detail::apply_scenario_override(edited, Override{p, "0.375"});
    detail::ScenarioValues by_file = read_doc(edited);
    detail::ScenarioValues by_setter = base;
    (*setter)(by_setter, detail::quantity_value(nlohmann::json(0.375), setter->dim, base.units, p));
    EXPECT_EQ(fields(by_file), fields(by_setter)) << p;
    ++set;
  }
  EXPECT_GT(set, 100u);
  // "wind": [x, y, z] is the vector, and has no keys.
  const nlohmann::json array_wind = nlohmann::json::parse(R"({"wind": [1, 2, 3]})");
  const detail::ScenarioValues w = read_doc(array_wind);
  const auto c = detail::value_setter(w, "wind.2");
  ASSERT_TRUE(c.has_value());
  detail::ScenarioValues by_setter = w;
  (*c)(by_setter, 0.375);
  nlohmann::json edited = array_wind;
  detail::apply_scenario_override(edited, Override{"wind.2", "0.375"});
  detail::ScenarioValues by_file = read_doc(edited);
  EXPECT_EQ(fields(by_file), fields(by_setter));
  EXPECT_FALSE(detail::value_setter(w, "wind.speed").has_value());
  EXPECT_FALSE(detail::value_setter(read_doc(nlohmann::json::parse("{}")), "recovery.0.cd").has_value());
}

// A default written as --set would write it: a bare number in the scenario's units, a word, true or false.
std::string written(const ScenarioKey& k, UnitSystem u) {
  switch (k.init.kind) {
    case KeyDefault::Kind::word: return std::string(k.init.word);
    case KeyDefault::Kind::flag: return k.init.flag ? "true" : "false";
    default: {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", from_si(detail::default_si(k, u), k.dim, u));
      return buf;
    }
  }
}

// The same flight: the problem's main numbers and the summary.
::testing::AssertionResult same_flight(const Scenario& a, const Scenario& b) {
  const Problem &p = a.problem, &q = b.problem;
  const double fp[] = {p.gravity, p.body.mass, p.body.area, p.body.diameter, p.launch.velocity.y(), p.solver.rtol,
                       p.solver.max_time, p.atmosphere.constant.density, p.atmosphere.constant.viscosity};
  const double fq[] = {q.gravity, q.body.mass, q.body.area, q.body.diameter, q.launch.velocity.y(), q.solver.rtol,
                       q.solver.max_time, q.atmosphere.constant.density, q.atmosphere.constant.viscosity};
  for (std::size_t i = 0; i < std::size(fp); ++i)
    if (!near(fp[i], fq[i])) return ::testing::AssertionFailure() << "problem field " << i << ": " << fp[i] << " vs " << fq[i];
  if (p.solver.force_numeric != q.solver.force_numeric) return ::testing::AssertionFailure() << "force_numeric differs";
  const Summary x = solve(p, SolveOptions{}, nullptr);
  const Summary y = solve(q, SolveOptions{}, nullptr);
  if (x.status != y.status) return ::testing::AssertionFailure() << "status differs";
  if (!near(x.final_state.t, y.final_state.t) || !near(x.max_speed, y.max_speed)) {
    return ::testing::AssertionFailure() << "flight differs: t " << x.final_state.t << " vs " << y.final_state.t;
  }
  for (int i = 0; i < x.final_state.x.size(); ++i)
    if (!near(x.final_state.x[i], y.final_state.x[i])) return ::testing::AssertionFailure() << "state " << i << " differs";
  return ::testing::AssertionSuccess();
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The constant air's keys whose presence also chooses how another value is
// derived, and the value each one sets itself. A temperature given sets the
// viscosity by Sutherland's law at it (left out, the viscosity is
// atmosphere.viscosity's default, the ISA sea-level value), a pressure given
// the density of moist air (left out, atmosphere.density's default); a
// viscosity left out follows a given temperature.
double own_value(const std::string& path, const Problem& p) {
  return path == "atmosphere.temperature" ? p.atmosphere.constant.temperature : p.atmosphere.constant.pressure;
}
bool chooses_a_derivation(const std::string& path) {
  return path == "atmosphere.temperature" || path == "atmosphere.pressure";
}

// A key left out and the same key set to its row's default give the same
// flight, on every shipped scenario where both are valid: derive() has no
// default of its own for a key whose row has one.
TEST(ScenarioKeys, LeavingAKeyOutIsSettingItToItsDefault) {
  std::vector<std::string> with_default;
  for (const std::string& p : scenario_key_paths())
    if (find_scenario_key(p)->init.kind != KeyDefault::Kind::none && p != "units") with_default.push_back(p);
  ASSERT_GT(with_default.size(), 35u);
  const std::filesystem::path dir = std::filesystem::path(TRAJ_SOURCE_DIR) / "scenarios";
  std::map<std::string, int> compared;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    nlohmann::json doc = nlohmann::json::parse(read_text(e.path()));
    if (doc.is_array()) doc = doc.at(0);
    const std::string text = doc.dump();
    const SourceInfo src{e.path().filename().string(), dir.string()};
    const Override cap{"solver.max_steps", "20000"};  // bounded, as both routes get it
    Scenario plain;
    try {
      plain = parse_scenarios(text, src, {cap}).at(0);
    } catch (const InputError&) {
      continue;
    }
    ASSERT_NE(plain.values, nullptr);
    const detail::ScenarioValues& v = *plain.values;
    for (const std::string& p : with_default) {
      const ScenarioKey& k = *find_scenario_key(p);
      // Only where the file leaves the key out (and holds its object's array element).
      detail::ScenarioValues copy = v;
      if (shown(k, copy, 0) != "absent") continue;
      Scenario with;
      try {
        with = parse_scenarios(text, src, {cap, Override{p, written(k, v.units)}}).at(0);
      } catch (const InputError&) {
        continue;  // a key this scenario cannot take (an isa key on constant air)
      }
      if (p == "atmosphere.viscosity" && v.atmosphere.temperature) continue;  // Sutherland's at that temperature
      // Written or not, these decide whether the scenario has a ground: a sight makes it a
      // shooter's, without one until target.height is written (docs/scenario-format.md).
      if (p == "launch.sight_height" || p == "target.height") {
        EXPECT_TRUE(same_flight(plain, with) || with.problem.target.ground != plain.problem.target.ground)
            << src.name << " " << p;
        ++compared[p];
        continue;
      }
      if (chooses_a_derivation(p)) {
        EXPECT_EQ(own_value(p, plain.problem), detail::default_si(k, UnitSystem::si)) << src.name << " " << p;
        EXPECT_TRUE(near(own_value(p, plain.problem), own_value(p, with.problem))) << src.name << " " << p;
        ++compared[p];
        continue;
      }
      EXPECT_TRUE(same_flight(plain, with)) << src.name << " " << p << "=" << written(k, v.units);
      ++compared[p];
    }
  }
  // Every shipped staged rocket gives its stages' dry_mass: DeriveTakesEachDefaultFromItsRow covers that default.
  for (const std::string& p : with_default) {
    if (p == "rocket.stages.0.dry_mass") continue;
    EXPECT_GT(compared[p], 0) << p << ": no shipped scenario takes it";
  }
}

// The schema's node of a dotted path (array elements as 0): the same objects
// the table nests, as scenario_schema.cpp writes them.
const nlohmann::json* schema_node(const nlohmann::json& schema, const std::string& path) {
  const nlohmann::json* node = &schema;
  const ScenarioObject* o = &scenario_object(ScenarioObjectId::root);
  for (std::size_t start = 0; start <= path.size();) {
    std::size_t dot = path.find('.', start);
    if (dot == std::string::npos) dot = path.size();
    const std::string part = path.substr(start, dot - start);
    start = dot + 1;
    const bool last = start > path.size();
    if (part.find_first_not_of("0123456789") == std::string::npos) continue;  // an index: the items are taken
    const ScenarioKey* k = nullptr;
    for (const ScenarioKey& c : o ? o->keys : std::span<const ScenarioKey>{})
      if (c.name == part) k = &c;
    if (!k || !node->contains("properties") || !node->at("properties").contains(part)) return nullptr;
    node = &node->at("properties").at(part);
    o = k->object != ScenarioObjectId::count_ ? &scenario_object(k->object) : nullptr;
    if (last) break;
    if (k->kind == KeyKind::object_array) node = &node->at("items");
    if (k->kind == KeyKind::vector3_or_object || k->kind == KeyKind::word_or_object) {
      node = &node->at("anyOf").at(1);  // the object form
    }
  }
  return node;
}

constexpr double kSameSi = 1e-12;  // relative: one number converted to SI by two routes

// Every number of the format, through its one row: the schema states the
// row's units and default, a bare number in an English file is read in the
// row's dimension and put in the row's field, and --set/--vary's setter and
// path_dimension take the row's dimension. English units tell the
// dimensions apart (a length is feet, a mass slugs, a temperature degF).
TEST(ScenarioKeys, TheSchemaTheFileAndTheSetterAgreeOnEveryNumbersDimension) {
  const nlohmann::json schema = nlohmann::json::parse(scenario_json_schema());
  nlohmann::json doc = nlohmann::json::parse(kEveryKey);
  doc["units"] = "english";
  const detail::ScenarioValues base = read_doc(doc);
  int numbers = 0, described = 0;
  for (const std::string& p : every_path()) {
    const ScenarioKey& k = *find_scenario_key(p);
    const nlohmann::json* node = schema_node(schema, p);
    ASSERT_NE(node, nullptr) << p << ": not in the schema";
    const std::string d = node->value("description", "");
    EXPECT_NE(d.find(std::string(k.description)), std::string::npos) << p;
    if (!k.fallback.empty()) {
      EXPECT_NE(d.find(cat({"Default: ", k.fallback, "."})), std::string::npos) << p << ": " << d;
      ++described;
    }
    const bool vector = k.kind == KeyKind::vector3;
    if (!is_quantity(k) && !vector) continue;
    if (k.dim != Dim::none && k.dim != Dim::fraction) {
      EXPECT_NE(d.find(cat({"Bare numbers: ", unit_symbol(k.dim, UnitSystem::si)})), std::string::npos) << p << ": " << d;
      EXPECT_NE(d.find(unit_symbol(k.dim, UnitSystem::english)), std::string::npos) << p << ": " << d;
    }
    // recovery[0] deploys by altitude: a time would give it two triggers (and recovery[1] the reverse).
    if (p == "recovery.0.deploy.time" || p == "recovery.1.deploy.altitude") continue;
    const std::string number = vector ? p + ".1" : p;
    nlohmann::json edited = doc;
    detail::apply_scenario_override(edited, Override{number, "0.375"});
    detail::ScenarioValues v = read_doc(edited);
    const double expected = detail::quantity_value(nlohmann::json(0.375), k.dim, UnitSystem::english, number);
    const detail::Slot at = k.at(v, index_in(p));
    double read = std::nan("");
    if (const auto* x = std::get_if<detail::OptD*>(&at.to); x && **x) read = ***x;
    if (const auto* x = std::get_if<detail::NumberOrWord>(&at.to); x && *x->number) read = **x->number;
    if (const auto* x = std::get_if<std::optional<Vec3>*>(&at.to); x && **x) read = (***x)[1];
    EXPECT_NEAR(read, expected, kSameSi * std::fabs(expected)) << number << ": the file's value in SI";
    const auto setter = detail::value_setter(base, number);
    ASSERT_TRUE(setter.has_value()) << number;
    EXPECT_EQ(setter->dim, k.dim) << number;
    EXPECT_EQ(detail::path_dimension(number), std::optional<Dim>(k.dim)) << number;
    detail::ScenarioValues by_setter = base;
    (*setter)(by_setter, expected);
    EXPECT_EQ(fields(by_setter), fields(v)) << number << ": the setter's value and the file's";
    ++numbers;
  }
  EXPECT_GT(numbers, 100);
  EXPECT_GT(described, 40);
}

// derive() takes each default from its row: a scenario that leaves the keys
// out gets exactly the row's value in SI, in either unit system, and it is the
// core's own default where the core has one (a library user gets the same).
TEST(ScenarioKeys, DeriveTakesEachDefaultFromItsRow) {
  for (const UnitSystem u : {UnitSystem::si, UnitSystem::english}) {
    SCOPED_TRACE(u == UnitSystem::si ? "si" : "english");
    const auto derived = [&](std::string_view doc) {
      const std::string units = u == UnitSystem::si ? "si" : "english";
      return parse_scenarios(cat({"{\"units\": \"", units, "\", ", doc.substr(1)}), {"t.json", ""}, {}).at(0);
    };
    const auto row = [&](std::string_view path) { return detail::default_si(*find_scenario_key(path), u); };
    const auto flag = [](std::string_view path) { return find_scenario_key(path)->init.flag; };
    const auto word = [](std::string_view path) { return find_scenario_key(path)->init.word; };

    // A point mass in a vacuum.
    const Scenario plain = derived(R"({"launch": {"speed": 10, "angle": 30}, "target": {}})");
    const Problem& p = plain.problem;
    EXPECT_EQ(p.gravity, row("gravity"));
    EXPECT_EQ(p.gravity, u == UnitSystem::si ? 9.8 : 32.2 * 0.3048);
    EXPECT_EQ(p.body.mass, row("body.mass"));
    EXPECT_EQ(p.body.mass, BodyDef{}.mass);
    EXPECT_EQ(p.launch.position, Vec3(row("launch.x"), row("launch.height"), row("launch.z")));
    EXPECT_EQ(p.sight.height, row("launch.sight_height"));
    EXPECT_EQ(p.sight.look_angle, row("launch.look_angle"));
    EXPECT_EQ(p.target.height, row("target.height"));
    EXPECT_EQ(p.solver.method, SolverDef{}.method);
    EXPECT_EQ(word("solver.method"), "dop853");
    EXPECT_EQ(p.solver.force_numeric, flag("solver.numeric"));
    EXPECT_EQ(p.solver.rtol, row("solver.rtol"));
    EXPECT_EQ(p.solver.atol, row("solver.atol"));
    EXPECT_EQ(p.solver.dt, row("solver.dt"));
    EXPECT_EQ(p.solver.min_step, row("solver.min_step"));
    EXPECT_EQ(p.solver.initial_step, row("solver.initial_step"));
    const SolverDef core;
    EXPECT_EQ(core.rtol, row("solver.rtol"));
    EXPECT_EQ(core.atol, row("solver.atol"));
    EXPECT_EQ(core.dt, row("solver.dt"));
    EXPECT_EQ(core.min_step, row("solver.min_step"));
    EXPECT_EQ(core.initial_step, row("solver.initial_step"));
    EXPECT_EQ(p.atmosphere.constant.density, row("atmosphere.density"));
    EXPECT_EQ(p.atmosphere.constant.viscosity, row("atmosphere.viscosity"));
    EXPECT_EQ(AirState{}.viscosity, row("atmosphere.viscosity"));

    // Drag in constant air, on a rotating Earth.
    const Scenario air = derived(R"({"body": {"mass": 1, "diameter": 0.1}, "drag": {"cd": 0.5},
        "launch": {"speed": 10, "angle": 30}, "atmosphere": {"viscosity": 1.8e-5}, "earth": {"latitude": 45, "azimuth": 0}})");
    const Problem& q = air.problem;
    ASSERT_TRUE(q.drag && q.earth);
    EXPECT_EQ(q.drag->cd_scale, row("drag.cd_scale"));
    EXPECT_EQ(q.atmosphere.model, AtmosphereModel::constant);
    EXPECT_EQ(word("atmosphere.model"), "constant");
    EXPECT_EQ(q.atmosphere.constant.density, row("atmosphere.density"));
    EXPECT_EQ(q.atmosphere.constant.temperature, row("atmosphere.temperature"));
    EXPECT_EQ(q.atmosphere.constant.pressure, row("atmosphere.pressure"));
    EXPECT_EQ(q.earth->rotation, row("earth.rotation"));
    EXPECT_EQ(q.earth->rotation, EarthDef{}.rotation);
    const Scenario isa = derived(R"({"body": {"mass": 1, "diameter": 0.1}, "drag": {"cd": 0.5},
        "launch": {"speed": 10, "angle": 30}, "atmosphere": {"model": "isa"}})");
    EXPECT_EQ(isa.problem.atmosphere.site_altitude, row("atmosphere.site_altitude"));
    EXPECT_EQ(isa.problem.atmosphere.temperature_offset, row("atmosphere.temperature_offset"));

    // Spin with a model that has a C_D fit, and a rifled bullet.
    const Scenario spin = derived(R"({"body": {"mass": 0.145, "diameter": 0.074}, "drag": {"cd": 0.3},
        "launch": {"speed": 40, "angle": 20}, "spin": {"rate": 200, "model": "nathan"}})");
    ASSERT_TRUE(spin.problem.spin);
    EXPECT_EQ(spin.problem.spin->use_model_cd, flag("spin.use_model_cd"));
    const Scenario rifle = derived(R"({"body": {"mass": 0.01, "diameter": 0.00782, "length": 0.03, "twist": "1:10 in"},
        "drag": {"model": "G7", "bc": 0.3}, "launch": {"speed": 800, "angle": 1}})");
    ASSERT_TRUE(rifle.problem.twist);
    EXPECT_EQ(rifle.problem.twist->right_hand, word("body.twist_direction") == "right");

    // A rocket of two stages with a parachute.
    const Scenario rocket = derived(R"({"body": {"mass": 0.05, "diameter": 0.025}, "drag": {"cd": 0.5},
        "rocket": {"delay": 2, "stages": [{"propellant_mass": 0.01, "burn_rate": 0.01, "exhaust_velocity": 800},
                                          {"propellant_mass": 0.01, "burn_rate": 0.01, "exhaust_velocity": 800}]},
        "recovery": [{"cd": 1.5, "diameter": 0.3, "deploy": {"event": "apogee"}}]})");
    const Problem& r = rocket.problem;
    ASSERT_TRUE(r.rocket);
    ASSERT_EQ(r.rocket->stages.size(), 2u);
    EXPECT_EQ(r.rocket->rail_length, row("rocket.rail_length"));
    EXPECT_EQ(r.rocket->wait_for_liftoff, flag("rocket.wait_for_liftoff"));
    EXPECT_EQ(r.rocket->wait_for_liftoff, RocketDef{}.wait_for_liftoff);
    EXPECT_EQ(r.rocket->track_spent_stages, flag("rocket.track_spent_stages"));
    EXPECT_EQ(r.rocket->stages[1].ignition_delay, row("rocket.stages.N.ignition_delay"));
    EXPECT_EQ(r.rocket->stages[0].dropped_mass, row("rocket.stages.N.dry_mass"));  // a constant burn leaves only its airframe
    ASSERT_EQ(r.recovery.size(), 1u);
    EXPECT_EQ(r.recovery[0].delay, row("recovery.N.deploy.delay"));
    EXPECT_EQ(r.recovery[0].inflation_time, row("recovery.N.inflation_time"));
    EXPECT_EQ(r.recovery[0].replaces_body_drag, flag("recovery.N.replaces_body_drag"));
  }
}

TEST(ScenarioKeys, EveryScalarPathIsAQuantityOfTheTable) {
  const auto paths = detail::scalar_value_paths();
  ASSERT_GT(paths.size(), 50u);
  for (std::string_view p : paths) {
    const ScenarioKey* k = find_scenario_key(p);
    ASSERT_NE(k, nullptr) << p;
    EXPECT_TRUE(is_quantity(*k)) << p;
  }
}

TEST(ScenarioKeys, EveryQuantityPathHasTheTablesDimension) {
  // Including the array members (wind.layers.0.altitude, recovery.0.deploy.delay) path_dimension knows apart.
  int n = 0;
  for (const std::string& p : scenario_key_paths()) {
    const ScenarioKey* k = find_scenario_key(p);
    ASSERT_NE(k, nullptr) << p;
    if (!is_quantity(*k)) continue;
    const auto d = detail::path_dimension(p);
    ASSERT_TRUE(d.has_value()) << p;
    EXPECT_EQ(*d, k->dim) << p;
    ++n;
  }
  EXPECT_GT(n, 75);
}

// The default in words (the schema's "Default: ...") says the row's typed
// default: its first quantity, up to " (", read in the units it names.
TEST(ScenarioKeys, TheDefaultInWordsIsTheTypedDefault) {
  const auto head = [](std::string_view text) { return text.substr(0, text.find(" (")); };
  int n = 0;
  for (const std::string& p : scenario_key_paths()) {
    const ScenarioKey& k = *find_scenario_key(p);
    if (k.init.kind == KeyDefault::Kind::none) continue;
    ++n;
    ASSERT_FALSE(k.fallback.empty()) << p << ": a typed default the schema does not show";
    switch (k.init.kind) {
      case KeyDefault::Kind::word: EXPECT_EQ(k.fallback, k.init.word) << p; break;
      case KeyDefault::Kind::flag: EXPECT_EQ(k.fallback, k.init.flag ? "true" : "false") << p; break;
      case KeyDefault::Kind::number:
        EXPECT_TRUE(near(parse_quantity(head(k.fallback), k.dim, UnitSystem::si, p), k.init.si)) << p << ": " << k.fallback;
        break;
      case KeyDefault::Kind::by_units: {
        const std::string_view text = k.fallback;
        const std::size_t comma = text.find(", ");
        ASSERT_NE(comma, std::string_view::npos) << p;
        EXPECT_TRUE(near(parse_quantity(head(text), k.dim, UnitSystem::si, p), detail::default_si(k, UnitSystem::si)))
            << p;
        EXPECT_TRUE(near(parse_quantity(head(text.substr(comma + 2)), k.dim, UnitSystem::english, p),
                         detail::default_si(k, UnitSystem::english)))
            << p;
        break;
      }
      case KeyDefault::Kind::none: break;
    }
  }
  EXPECT_GT(n, 35);
}

TEST(ScenarioKeys, PathsAreUniqueAndFound) {
  std::set<std::string> seen;
  for (const std::string& p : scenario_key_paths()) EXPECT_TRUE(seen.insert(p).second) << p;
  EXPECT_NE(find_scenario_key("wind.layers.N.altitude"), nullptr);
  EXPECT_NE(find_scenario_key("rocket.stages.12.dry_mass"), nullptr);
  EXPECT_EQ(find_scenario_key("rocket.stages.dry_mass"), nullptr);
  EXPECT_EQ(find_scenario_key("launch.sped"), nullptr);
  EXPECT_EQ(find_scenario_key("launch.speed.x"), nullptr);
}

TEST(ScenarioKeys, ObjectNamesFollowTheKeys) {
  for (const ScenarioObject& o : scenario_objects()) {
    ASSERT_EQ(o.names.size(), o.keys.size()) << o.path;
    for (std::size_t i = 0; i < o.keys.size(); ++i) EXPECT_EQ(o.names[i], o.keys[i].name) << o.path;
    EXPECT_EQ(&scenario_object(o.id), &o) << o.path;
  }
}

// A scenario in which `path` takes a word; "@" stands for the JSON value.
struct WordCase {
  std::string_view path;
  std::string doc;
};

std::string with(std::string doc, const std::string& value) { return doc.replace(doc.find('@'), 1, value); }


TEST(ScenarioKeys, TheDerivationAcceptsEveryWordOfTheTableAndNoOther) {
  const std::string spin = R"({"body": {"mass": 0.145, "diameter": 0.074, "length": 0.1}, "drag": {"cd": 0.3},
                               "launch": {"speed": 40, "angle": 20}, "spin": {"rate": 200, "model": @, "cl": 0.2}})";
  const std::string rocket = R"({"body": {"mass": 0.05, "diameter": 0.025}, "drag": {"cd": 0.5},
      "rocket": {"propellant_mass": 0.01, "burn_rate": 0.01, "exhaust_velocity": 800, "delay": 2},
      "recovery": [{"cd": 1.5, "diameter": 0.3, "deploy": @}]})";
  const WordCase cases[] = {
      {"units", R"({"units": @, "launch": {"speed": 10, "angle": 45}})"},
      {"body.twist_direction", R"({"body": {"mass": 0.01, "diameter": 0.00782, "length": 0.03, "twist": "1:10 in",
          "twist_direction": @}, "drag": {"model": "G7", "bc": 0.3}, "launch": {"speed": 800, "angle": 1}})"},
      {"drag.model", R"({"body": {"mass": 0.01, "diameter": 0.00782}, "drag": {"model": @, "bc": 0.3},
          "launch": {"speed": 800, "angle": 1}})"},
      {"atmosphere.model", R"({"body": {"mass": 1, "diameter": 0.1}, "drag": {"cd": 0.5}, "atmosphere": {"model": @},
          "launch": {"speed": 50, "angle": 45}})"},
      {"solver.method", R"({"launch": {"speed": 10, "angle": 45}, "solver": {"method": @}})"},
  };
  for (const WordCase& c : cases) {
    const ScenarioKey* k = find_scenario_key(c.path);
    ASSERT_NE(k, nullptr) << c.path;
    ASSERT_FALSE(k->words.empty()) << c.path;
    for (std::string_view w : k->words) {
      EXPECT_NO_THROW(parse_scenarios(with(c.doc, cat({"\"", w, "\""})), {"t.json", ""}, {}))
          << c.path << " " << w;
    }
    EXPECT_THROW(parse_scenarios(with(c.doc, "\"no_such_word\""), {"t.json", ""}, {}), InputError) << c.path;
  }
  for (std::string_view w : find_scenario_key("spin.model")->words) {
    std::string doc = with(spin, cat({"\"", w, "\""}));
    if (w != "cl") doc.replace(doc.find(", \"cl\": 0.2"), 11, "");
    EXPECT_NO_THROW(parse_scenarios(doc, {"t.json", ""}, {})) << w;
  }
  EXPECT_THROW(parse_scenarios(with(spin, "\"kutta\""), {"t.json", ""}, {}), InputError);
  for (std::string_view w : find_scenario_key("recovery.0.deploy")->words) {
    EXPECT_NO_THROW(parse_scenarios(with(rocket, cat({"\"", w, "\""})), {"t.json", ""}, {})) << w;
    EXPECT_NO_THROW(parse_scenarios(with(rocket, cat({"{\"event\": \"", w, "\"}"})), {"t.json", ""}, {})) << w;
  }
  EXPECT_THROW(parse_scenarios(with(rocket, "\"burnout\""), {"t.json", ""}, {}), InputError);
  // The launch cases, each with heights that give it.
  const std::pair<std::string_view, std::string> launch_cases[] = {
      {"same_level", R"({"launch": {"speed": 10, "angle": 45}})"},
      {"target_higher", R"({"launch": {"speed": 30, "angle": 45}, "target": {"height": 5}})"},
      {"target_lower", R"({"launch": {"speed": 10, "angle": 45, "height": 5}})"},
      {"dropped", R"({"launch": {"speed": 10, "angle": 0, "height": 5}})"},
  };
  const ScenarioKey* kc = find_scenario_key("case");
  ASSERT_EQ(kc->words.size(), std::size(launch_cases));
  for (std::size_t i = 0; i < kc->words.size(); ++i) {
    EXPECT_EQ(kc->words[i], launch_cases[i].first);
    const std::string doc = cat({"{\"case\": \"", launch_cases[i].first, "\", ", std::string_view(launch_cases[i].second).substr(1)});
    EXPECT_NO_THROW(parse_scenarios(doc, {"t.json", ""}, {})) << doc;
  }
}

TEST(ScenarioKeys, DragModelsAreTheStandardDragFunctions) {
  const ScenarioKey* k = find_scenario_key("drag.model");
  ASSERT_NE(k, nullptr);
  EXPECT_TRUE(k->any_case);
  const auto names = standard_drag_function_names();
  ASSERT_EQ(k->words.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(k->words[i], names[i]);
}

}  // namespace
}  // namespace traj::io
