// The key table's lookups (traj/io/scenario_keys.hpp); the rows are in
// scenario_table.hpp.
#include "traj/io/scenario_keys.hpp"

#include <fmt/format.h>

#include "scenario_detail.hpp"
#include "scenario_table.hpp"
#include "traj/io/error.hpp"

namespace traj::io {

namespace {

using detail::keys::kObjects;

constexpr bool in_order() {
  for (std::size_t i = 0; i < std::size(kObjects); ++i)
    if (kObjects[i].id != static_cast<ScenarioObjectId>(i)) return false;
  return true;
}
static_assert(in_order(), "kObjects is in ScenarioObjectId order");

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

const ScenarioKey* find_scenario_key(std::string_view dotted_path) { return detail::keys::find_key(dotted_path); }

void check_key_path(std::string_view dotted_path, std::string_view what) {
  const ScenarioObject* o = &scenario_object(ScenarioObjectId::root);
  std::string walked;
  bool want_index = false;  // after an array of objects: an element's index, then its keys
  for (std::size_t start = 0; start <= dotted_path.size();) {
    std::size_t dot = dotted_path.find('.', start);
    if (dot == std::string_view::npos) dot = dotted_path.size();
    const std::string_view part = dotted_path.substr(start, dot - start);
    start = dot + 1;
    walked = walked.empty() ? std::string(part) : walked + "." + std::string(part);
    if (want_index) {
      if (!detail::keys::is_index(part) || part == "N") return;  // the override's own message
      want_index = false;
      continue;
    }
    const ScenarioKey* k = nullptr;
    for (const ScenarioKey& c : o->keys)
      if (c.name == part) k = &c;
    if (!k) {
      if (part.empty()) return;  // the override's own message ("empty key in path")
      const std::string hint = part.size() <= 64 ? closest(part, o->names) : std::string();
      if (!hint.empty()) throw InputError(fmt::format("{}: {}: unknown key (did you mean \"{}\"?)", what, clip(walked), hint));
      std::string list;
      for (std::string_view c : o->names) list += fmt::format("{}{}", list.empty() ? "" : ", ", c);
      throw InputError(fmt::format("{}: {}: unknown key (expected one of: {})", what, clip(walked), list));
    }
    switch (k->kind) {
      case KeyKind::object:
      case KeyKind::word_or_object: o = &scenario_object(k->object); break;
      case KeyKind::object_array:
        o = &scenario_object(k->object);
        want_index = true;
        break;
      case KeyKind::vector3_or_object:
        // wind.0 (a component of the array form) or wind.speed (a key of the object form)
        if (start <= dotted_path.size() && detail::keys::is_index(dotted_path.substr(start, dotted_path.find('.', start) - start))) {
          return;
        }
        o = &scenario_object(k->object);
        break;
      default: return;  // a value: what follows it is the override's to refuse
    }
  }
}

std::vector<std::string> scenario_key_paths() {
  std::vector<std::string> out;
  add_paths(scenario_object(ScenarioObjectId::root), "", out);
  return out;
}

}  // namespace traj::io

namespace traj::io::detail {

bool names_file(std::string_view dotted_path) {
  const ScenarioKey* k = keys::find_key(dotted_path);
  return k && (k->read == &read_cd_table || k->read == &read_rocket_motor || k->read == &read_stage_motor);
}

}  // namespace traj::io::detail
