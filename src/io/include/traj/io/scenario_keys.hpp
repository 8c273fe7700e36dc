#pragma once
// The scenario format as data: every object a scenario may hold, its keys,
// what each key takes (JSON type, dimension, allowed words), where its value
// lives in the typed values, its default and a one-line description. One
// row per key drives the parser (scenario_read.cpp reads every key through
// its row), the --set/--vary setters (scenario_paths.cpp), derive()'s
// defaults, `traj schema` and the shell completions, so they cannot drift
// apart: a new key is one row here, plus its use in derive().
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "traj/io/units.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

struct SourceInfo;

namespace detail {
struct ScenarioValues;
struct Slot;  // a typed field of the values (scenario_access.hpp)
class Reader;
}  // namespace detail

// The objects of the format; scenario_object(id) describes each.
enum class ScenarioObjectId {
  root,          // the scenario itself
  body,
  launch,
  target,
  drag,
  atmosphere,
  wind,
  wind_layer,    // wind.layers[i]
  wind_segment,  // wind.segments[i]
  earth,
  spin,
  solver,
  output,
  rocket,
  rocket_stage,  // rocket.stages[i]
  mass_rate,
  recovery,      // recovery[i]
  deploy,        // recovery[i].deploy in its object form
  count_,
};

// What a key's value may be.
enum class KeyKind {
  quantity,          // a number in the scenario's unit system, or a string with a unit ("30 m/s")
  quantity_or_word,  // a number, or one of `words` (drag.cd: 0.47 or "smooth_sphere")
  text,              // any string (a name, a file path)
  word,              // one of `words` (a model name)
  boolean,           // true or false
  whole,             // a whole number
  vector3,           // [x, y, z], each a quantity
  object,            // the object `object`
  object_array,      // an array of objects `object`
  vector3_or_object, // [x, y, z] of quantities, or the object `object` (wind)
  word_or_object,    // one of `words`, or the object `object` (recovery[i].deploy)
};

// A key's default as a typed value: what derive() takes when the key is left
// out. Defaults that follow from other values ("0 (90 for a rocket)", "from
// the problem") have none here; `fallback` says them in words.
struct KeyDefault {
  enum class Kind { none, number, by_units, word, flag };
  Kind kind = Kind::none;
  double si = 0.0;         // number (SI); by_units: in an SI scenario (SI)
  double english = 0.0;    // by_units: in an English scenario, in English units
  std::string_view word{};  // word
  bool flag = false;       // flag
};
constexpr KeyDefault default_number(double si) { return {KeyDefault::Kind::number, si}; }
constexpr KeyDefault default_by_units(double si, double english) { return {KeyDefault::Kind::by_units, si, english}; }
constexpr KeyDefault default_word(std::string_view w) { return {KeyDefault::Kind::word, 0.0, 0.0, w}; }
constexpr KeyDefault default_flag(bool f) { return {KeyDefault::Kind::flag, 0.0, 0.0, {}, f}; }

struct ScenarioKey;
// Where a key's value lives in the typed values; `index` is the element of
// the array the key's object belongs to (wind.layers[index]), else 0.
using KeyAccess = detail::Slot (*)(detail::ScenarioValues& v, std::size_t index);
// A hand-written reader for a form the kind alone does not settle (a twist
// "1:10 in", a file to load, "wind": [x, y, z]); called when the key is given.
using KeyRead = void (*)(const detail::Reader& r, const ScenarioKey& k, detail::ScenarioValues& v, std::size_t index,
                         const SourceInfo& src);

struct ScenarioKey {
  std::string_view name;
  KeyKind kind;
  Dim dim = Dim::none;                        // of a quantity or vector
  std::span<const std::string_view> words{};  // the accepted words, canonical spelling first
  ScenarioObjectId object = ScenarioObjectId::count_;  // of object, object_array, ..._or_object
  std::string_view fallback;                  // the default, as text; empty: none (or "required")
  std::string_view description;
  KeyAccess at = nullptr;                     // the value's field (an object's: its "present" flag)
  KeyDefault init{};                          // the default, typed (see fallback)
  KeyRead read = nullptr;                     // else read by kind, through `at`
  // Words accepted in any letter case (drag.model: "g7" is "G7").
  bool any_case = false;
};

struct ScenarioObject {
  ScenarioObjectId id;
  std::string_view path;  // "wind.layers[]", "" for the scenario itself
  std::string_view description;
  std::span<const ScenarioKey> keys;        // in the parser's order
  std::span<const std::string_view> names;  // the keys' names, same order (Reader::allow)
};

const ScenarioObject& scenario_object(ScenarioObjectId id);
std::span<const ScenarioObject> scenario_objects();  // every object, root first

// "launch.speed", "wind.layers.N.altitude": the key a dotted path of --set or
// --vary names (array indices as N or digits), or nullptr.
const ScenarioKey* find_scenario_key(std::string_view dotted_path);

// Throws InputError, naming `what` (the option as given: "--set launch.sped=50")
// and the path, when a part of a --set or --vary path is no key of the object
// it is in ("launch.sped: unknown key (did you mean \"speed\"?)"), so that a
// typo in an option is blamed on the option, not on the scenario it is
// applied to. Only keys are checked: whether the path fits a given scenario
// (a component of a wind given as an object) is the parser's to say.
void check_key_path(std::string_view dotted_path, std::string_view what);

// Every leaf key as a dotted path ("launch.speed", "rocket.stages.0.dry_mass",
// "recovery.0.deploy.altitude": arrays as index 0), for completion; vectors
// as themselves ("launch.velocity").
std::vector<std::string> scenario_key_paths();

// The JSON Schema (draft 2020-12) of one scenario object, generated from the
// table (indented with io::set_pretty_json).
std::string scenario_json_schema();

}  // namespace io
}  // namespace traj
