// The parser: a scenario's JSON object to its typed values (scenario_values.hpp).
// Every key is read through its row of the key table (scenario_table.hpp):
// the row says where the value goes and, by its kind and dimension, how to
// read it; a few rows name a hand-written reader for a form the kind does
// not settle. Keys, types and units are checked here; everything that
// relates one value to another, and every default, is derive()'s
// (scenario_derive.cpp).
#include <filesystem>

#include <fmt/format.h>

#include "overload.hpp"
#include "scenario_table.hpp"
#include "traj/io/error.hpp"
#include "traj/io/tables.hpp"

namespace traj::io::detail {

namespace {

template <class T>
T& field(const ScenarioKey& k, ScenarioValues& v, std::size_t i) {
  return *std::get<T*>(k.at(v, i).to);
}

// An array of objects: element i read as object k.object, index i.
template <class T>
void read_list(const Reader& r, const ScenarioKey& k, std::vector<T>& list, ScenarioValues& v, const SourceInfo& src,
               std::string_view what) {
  const json& items = r.at(k.name);
  if (!items.is_array()) r.fail(k.name, fmt::format("expected {}, got {}", what, describe(items)));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Reader e(items[i], fmt::format("{}[{}]", r.path(k.name), i), r.units());
    list.emplace_back();
    read_object(e, k.object, v, i, src);
  }
}

// One key, when the object gives it, by its row.
void read_key(const Reader& r, const ScenarioKey& k, ScenarioValues& v, std::size_t i, const SourceInfo& src) {
  if (!r.has(k.name)) return;
  if (k.read) return k.read(r, k, v, i, src);
  std::visit(Overload{
                 [&](bool* present) {  // an object
                   const Reader o = r.object(k.name);
                   *present = true;
                   read_object(o, k.object, v, i, src);
                 },
                 [&](OptD* x) { *x = r.quantity(k.name, k.dim); },
                 [&](NumberOrWord x) {
                   const json& j = r.at(k.name);
                   if (!j.is_string()) {
                     *x.number = r.quantity(k.name, k.dim);
                   } else if (j.get_ref<const std::string&>() == k.words[0]) {
                     *x.word = true;
                   } else {
                     r.fail(k.name, fmt::format("expected a number or \"{}\", got \"{}\"", k.words[0], j.get<std::string>()));
                   }
                 },
                 [&](std::optional<Vec3>* x) { *x = r.vec3(k.name, k.dim); },
                 [&](std::optional<std::string>* x) { *x = r.string(k.name); },
                 [&](std::optional<bool>* x) { *x = r.boolean_or(k.name, false); },
                 [&](std::optional<long>* x) { *x = r.integer_or(k.name, 0); },
                 [&](std::monostate) { r.fail(k.name, "internal error: the key table gives this key no field"); },
                 [&](auto* list) { read_list(r, k, *list, v, src, "an array"); },
             },
             k.at(v, i).to);
}

}  // namespace

void read_object(const Reader& r, ScenarioObjectId id, ScenarioValues& v, std::size_t index, const SourceInfo& src) {
  const ScenarioObject& o = scenario_object(id);
  r.allow(o.names);
  for (const ScenarioKey& k : o.keys) read_key(r, k, v, index, src);
}

// The hand-written readers the table's rows name.

void read_units(const Reader& r, const ScenarioKey& k, ScenarioValues& v, std::size_t, const SourceInfo&) {
  const std::string u = r.string(k.name);
  if (u == "si" || u == "SI") v.units = UnitSystem::si;
  else if (u == "english" || u == "English") v.units = UnitSystem::english;
  else r.fail(k.name, fmt::format("expected \"si\" or \"english\", got \"{}\"", u));
}

// Shooters write a twist as "1:10 in" (one turn in 10 inches); "10 in" says the same.
void read_twist(const Reader& r, const ScenarioKey& k, ScenarioValues& v, std::size_t i, const SourceInfo&) {
  OptD& twist = field<OptD>(k, v, i);
  const json& t = r.at(k.name);
  if (t.is_string() && t.get_ref<const std::string&>().starts_with("1:")) {
    const std::string text = t.get<std::string>();
    if (!split_quantity(text.substr(2))) {
      r.fail(k.name, fmt::format("expected a length per turn (\"1:10 in\" or \"10 in\"), got \"{}\"", text));
    }
    twist = quantity_value(json(text.substr(2)), k.dim, r.units(), r.path(k.name));
  } else {
    twist = r.quantity(k.name, k.dim);
  }
}

// A file the scenario names, loaded once here; why it could not be is derive()'s to report.
template <class File, class Load>
void load_file(const std::string& path, const SourceInfo& src, std::shared_ptr<const File>& out, std::string& error,
               bool& unreadable, Load load) {
  try {
    out = std::make_shared<const File>(load(find_data_file(path, src.base_dir)));
  } catch (const IoError& e) {
    error = e.what();
    unreadable = true;
  } catch (const InputError& e) {  // a damaged file: its name and line
    error = e.what();
  }
}

void read_cd_table(const Reader& r, const ScenarioKey& k, ScenarioValues& v, std::size_t, const SourceInfo& src) {
  DragValues& d = v.drag;
  d.cd_table_path = r.string(k.name);
  if (d.cd_table_path.empty()) r.fail(k.name, "expected a file name (a Mach, Cd CSV table), got an empty string");
  load_file(d.cd_table_path, src, d.cd_table, d.cd_table_error, d.cd_table_unreadable, [](const std::string& p) { return load_cd_table(p); });
}

void read_motor(const Reader& r, const ScenarioKey& k, StageValues& s, const SourceInfo& src) {
  s.motor_path = r.string(k.name);
  load_file(s.motor_path, src, s.motor, s.motor_error, s.motor_unreadable, [](const std::string& p) { return load_motor(p); });
}

void read_rocket_motor(const Reader& r, const ScenarioKey& k, ScenarioValues& v, std::size_t, const SourceInfo& src) {
  read_motor(r, k, v.rocket.own, src);
}

void read_stage_motor(const Reader& r, const ScenarioKey& k, ScenarioValues& v, std::size_t i, const SourceInfo& src) {
  read_motor(r, k, v.rocket.stages.at(i), src);
}

// "wind": [x, y, z], or the wind object.
void read_wind(const Reader& r, const ScenarioKey& k, ScenarioValues& v, std::size_t, const SourceInfo& src) {
  WindValues& w = v.wind;
  w.present = true;
  if (r.at(k.name).is_array()) {
    w.array_form = true;
    w.velocity = r.vec3(k.name, k.dim);
    return;
  }
  read_object(r.object(k.name), k.object, v, 0, src);
}

void read_stages(const Reader& r, const ScenarioKey& k, ScenarioValues& v, std::size_t, const SourceInfo& src) {
  read_list(r, k, v.rocket.stages, v, src, "an array of stages (from the bottom up)");
  v.rocket.stages_present = true;
}

void read_recovery(const Reader& r, const ScenarioKey& k, ScenarioValues& v, std::size_t, const SourceInfo& src) {
  read_list(r, k, v.recovery, v, src, "an array of devices");
}

// "deploy": "apogee" | "ejection" | {"event": "apogee" | "ejection"} | {"altitude": h} | {"time": t},
// an object with an optional "delay".
void read_deploy(const Reader& d, const ScenarioKey& k, ScenarioValues& values, std::size_t i, const SourceInfo&) {
  RecoveryValues& v = values.recovery.at(i);
  // `at` is the object holding the word: the device ("deploy": "x") or its deploy object ("event": "x").
  const auto kind_of = [&](const Reader& at, const std::string& word, std::string_view key) {
    if (word == "apogee") return DeployKind::apogee;
    if (word == "ejection") return DeployKind::ejection;
    at.fail(key, fmt::format("unknown deploy event \"{}\" (expected \"apogee\", \"ejection\", or an object with "
                             "altitude or time)", word));
  };
  if (d.at(k.name).is_string()) {
    v.kind = kind_of(d, d.string(k.name), k.name);
    return;
  }
  const Reader r = d.object(k.name);
  v.deploy_object = true;
  r.allow(scenario_object(k.object).names);
  const int n = int(r.has("event")) + int(r.has("altitude")) + int(r.has("time"));
  if (n != 1) r.fail("", "give exactly one of event, altitude, time");
  if (r.has("event")) v.kind = kind_of(r, r.string("event"), "event");
  if (r.has("altitude")) {
    v.kind = DeployKind::altitude;
    v.altitude = r.quantity("altitude", key("recovery.N.deploy.altitude").dim);
  }
  if (r.has("time")) {
    v.kind = DeployKind::time;
    v.time = r.quantity("time", key("recovery.N.deploy.time").dim);
  }
  v.delay = r.opt_quantity("delay", key("recovery.N.deploy.delay").dim);
}

ScenarioValues read_values(const json& j, const std::string& prefix, const SourceInfo& src, std::size_t index) {
  const Reader top(j, prefix, UnitSystem::si);
  top.allow(scenario_object(ScenarioObjectId::root).names);
  ScenarioValues v;
  v.prefix = prefix;
  v.source = src.name;
  v.index = index;
  // The unit system first: bare numbers of every other key are in it.
  const ScenarioKey& units = key("units");
  read_key(top, units, v, 0, src);
  const Reader r(j, prefix, v.units);
  for (const ScenarioKey& k : scenario_object(ScenarioObjectId::root).keys)
    if (&k != &units) read_key(r, k, v, 0, src);
  return v;
}

}  // namespace traj::io::detail
