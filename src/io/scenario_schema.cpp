// `traj schema`: the JSON Schema (draft 2020-12) of a scenario, generated
// from the table of keys (traj/io/scenario_keys.hpp), so it accepts the keys
// and types the parser accepts. What relates one value to another (drag takes
// exactly one of linear, cd, cd_table, model; a model name is known) stays
// the parser's and derive()'s, and the descriptions say it.
#include <string>

#include <fmt/format.h>

#include "traj/io/scenario_keys.hpp"
#include "traj/io/writers.hpp"

namespace traj::io {

namespace {

// What a string with a unit starts with: a number, as parse_quantity reads it.
constexpr std::string_view kQuantityPattern = R"(^\s*\+?-?\.?[0-9])";

std::string units_text(Dim d) {
  if (d == Dim::none) return {};
  if (d == Dim::fraction) return " Bare numbers: a fraction 0-1; or \"50 %\".";
  const std::string_view si = unit_symbol(d, UnitSystem::si);
  const std::string_view en = unit_symbol(d, UnitSystem::english);
  const std::string example = fmt::format("\"12 {}\"", si);
  if (si == en) return fmt::format(" Bare numbers: {}; or a string with a unit ({}).", si, example);
  return fmt::format(" Bare numbers: {} (SI), {} (English); or a string with a unit ({}).", si, en, example);
}

std::string description(const ScenarioKey& k) {
  std::string d(k.description);
  if (k.kind == KeyKind::quantity || k.kind == KeyKind::vector3 || k.kind == KeyKind::vector3_or_object) {
    d += units_text(k.dim);
  }
  if (!k.words.empty() && k.any_case) d += " Any letter case.";
  if (!k.fallback.empty()) d += fmt::format(" Default: {}.", k.fallback);
  return d;
}

void quantity(JsonWriter& j) {
  j.key("anyOf").begin_array();
  j.begin_object().field("type", "number").end_object();
  j.begin_object().field("type", "string").field("pattern", kQuantityPattern).end_object();
  j.end_array();
}

void words(JsonWriter& j, const ScenarioKey& k) {
  j.key("enum").begin_array();
  for (std::string_view w : k.words) j.value(w);
  j.end_array();
}

// "^([Gg]1|[Rr][Aa]4)$": the words in any letter case.
std::string any_case_pattern(const ScenarioKey& k) {
  std::string p = "^(";
  for (std::size_t i = 0; i < k.words.size(); ++i) {
    if (i > 0) p += '|';
    for (char c : k.words[i]) {
      const char lo = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      if (lo == up) p += c;
      else p += fmt::format("[{}{}]", up, lo);
    }
  }
  return p + ")$";
}

void object(JsonWriter& j, const ScenarioObject& o, std::string_view description);

void vector3(JsonWriter& j) {
  j.field("type", "array").field("minItems", 3).field("maxItems", 3);
  j.key("items").begin_object();
  quantity(j);
  j.end_object();
}

void key_schema(JsonWriter& j, const ScenarioKey& k) {
  j.begin_object();
  const std::string d = description(k);
  switch (k.kind) {
    case KeyKind::quantity:
      j.field("description", d);
      quantity(j);
      break;
    case KeyKind::quantity_or_word:
      j.field("description", d);
      j.key("anyOf").begin_array();
      j.begin_object().field("type", "number").end_object();
      j.begin_object();
      words(j, k);
      j.end_object();
      j.end_array();
      break;
    case KeyKind::text: j.field("description", d).field("type", "string"); break;
    case KeyKind::word:
      j.field("description", d);
      if (k.any_case) {
        j.key("anyOf").begin_array();
        j.begin_object();
        words(j, k);
        j.end_object();
        j.begin_object().field("type", "string").field("pattern", any_case_pattern(k)).end_object();
        j.end_array();
      } else {
        words(j, k);
      }
      break;
    case KeyKind::boolean: j.field("description", d).field("type", "boolean"); break;
    case KeyKind::whole: j.field("description", d).field("type", "integer"); break;
    case KeyKind::vector3:
      j.field("description", d);
      vector3(j);
      break;
    case KeyKind::object: object(j, scenario_object(k.object), d); break;
    case KeyKind::object_array:
      j.field("description", d).field("type", "array").key("items");
      j.begin_object();
      object(j, scenario_object(k.object), scenario_object(k.object).description);
      j.end_object();
      break;
    case KeyKind::vector3_or_object:
      j.field("description", d).key("anyOf").begin_array();
      j.begin_object();
      vector3(j);
      j.end_object();
      j.begin_object();
      object(j, scenario_object(k.object), scenario_object(k.object).description);
      j.end_object();
      j.end_array();
      break;
    case KeyKind::word_or_object:
      j.field("description", d).key("anyOf").begin_array();
      j.begin_object();
      words(j, k);
      j.end_object();
      j.begin_object();
      object(j, scenario_object(k.object), scenario_object(k.object).description);
      j.end_object();
      j.end_array();
      break;
  }
  j.end_object();
}

// The members of an object's schema (inside its braces).
void object(JsonWriter& j, const ScenarioObject& o, std::string_view description) {
  j.field("description", description).field("type", "object").field("additionalProperties", false);
  j.key("properties").begin_object();
  for (const ScenarioKey& k : o.keys) {
    j.key(k.name);
    key_schema(j, k);
  }
  j.end_object();
}

}  // namespace

std::string scenario_json_schema() {
  std::string out;
  JsonWriter j(out);
  j.begin_object();
  j.field("$schema", "https://json-schema.org/draft/2020-12/schema");
  j.field("title", "traj scenario (format v1)");
  object(j, scenario_object(ScenarioObjectId::root),
         "One traj scenario. A scenario file holds one such object, a JSON array of them (a batch) or JSON Lines "
         "(one object a line): validate each element or line against this schema. Bare numbers are in the "
         "scenario's unit system (units); any quantity may instead be a string with a unit (\"30 m/s\", "
         "\"100 yd\"). Relations between keys (drag takes exactly one of linear, cd, cd_table, model; "
         "spin.cl only with model \"cl\"; value ranges) are checked by traj itself.");
  j.end_object();
  out += '\n';
  return out;
}

}  // namespace traj::io
