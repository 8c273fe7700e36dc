// The key table's lookups (traj/io/scenario_keys.hpp); the rows are in
// scenario_table.hpp.
#include "traj/io/scenario_keys.hpp"

#include "scenario_table.hpp"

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

std::vector<std::string> scenario_key_paths() {
  std::vector<std::string> out;
  add_paths(scenario_object(ScenarioObjectId::root), "", out);
  return out;
}

}  // namespace traj::io
