// Dotted paths to the numeric scenario values that can be set directly
// (scenario_values.hpp, value_setter), found through the key table's rows
// (scenario_table.hpp): the row the path names gives the dimension and the
// field, so every number the parser reads can be set, and set where the
// parser puts it. Setting one is what --set does to the JSON document
// followed by a re-read, without the JSON: a key that --set would create
// marks its object present, and a number replaces a word ("cd":
// "smooth_sphere") just as it would in the document. The equivalence test
// (tests/unit/derive_equivalence_test.cpp) compares the two for every path of
// every shipped scenario.
#include <charconv>
#include <string_view>
#include <vector>

#include "overload.hpp"
#include "scenario_table.hpp"

namespace traj::io::detail {

namespace {

std::vector<std::string_view> split(std::string_view path) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

// A JSON array index as --set reads one: digits only, fewer than 9.
std::optional<std::size_t> index_of(std::string_view part) {
  if (part.empty() || part.size() >= 9 || part.find_first_not_of("0123456789") != std::string_view::npos) {
    return std::nullopt;
  }
  std::size_t i = 0;
  std::from_chars(part.data(), part.data() + part.size(), i);
  return i;
}

bool holds_nothing(const Slot& s) { return std::holds_alternative<std::monostate>(s.to); }

// The length of the array a row points at (0 for anything else).
std::size_t array_size(const Slot& s) {
  return std::visit(Overload{[](std::monostate) -> std::size_t { return 0; },
                             [](NumberOrWord) -> std::size_t { return 0; },
                             [](auto* field) -> std::size_t {
                               if constexpr (requires { field->size(); }) return field->size();
                               else return 0;
                             }},
                    s.to);
}

// The number `path` names, through the rows: in the values `v` (the array
// elements, vectors and forms they hold), or in any scenario (v null).
std::optional<ValueSetter> resolve(ScenarioValues* v, std::string_view path) {
  const std::vector<std::string_view> p = split(path);
  const ScenarioObject* o = &scenario_object(ScenarioObjectId::root);
  ValueSetter s;
  // [x, y, z]: the last part is a component.
  const auto component = [&](std::size_t n, const ScenarioKey& k) -> std::optional<ValueSetter> {
    const auto c = n + 2 == p.size() ? index_of(p[n + 1]) : std::nullopt;
    if (!c || *c >= 3) return std::nullopt;
    if (v) {
      const Slot at = k.at(*v, s.index);
      const auto* vec = std::get_if<std::optional<Vec3>*>(&at.to);
      if (!vec || !**vec) return std::nullopt;  // a vector the values hold
    }
    s.key = &k;
    s.dim = k.dim;
    s.component = static_cast<int>(*c);
    return s;
  };
  for (std::size_t n = 0; n < p.size(); ++n) {
    const ScenarioKey* k = nullptr;
    for (const ScenarioKey& c : o->keys)
      if (c.name == p[n]) k = &c;
    if (!k) return std::nullopt;
    const bool last = n + 1 == p.size();
    switch (k->kind) {
      case KeyKind::quantity:
      case KeyKind::quantity_or_word:
        if (!last || (v && holds_nothing(k->at(*v, s.index)))) return std::nullopt;
        s.key = k;
        s.dim = k->dim;
        return s;
      case KeyKind::vector3: return component(n, *k);
      case KeyKind::object:
      case KeyKind::word_or_object:
        if (v && holds_nothing(k->at(*v, s.index))) return std::nullopt;  // recovery[i].deploy as a word
        s.parent = k;
        break;
      case KeyKind::vector3_or_object:
        // wind: the array form is a vector, the object form holds keys.
        if (v ? std::holds_alternative<std::optional<Vec3>*>(k->at(*v, s.index).to) : !last && index_of(p[n + 1])) {
          return component(n, *k);
        }
        s.parent = k;
        break;
      case KeyKind::object_array: {
        const auto i = n + 1 < p.size() ? index_of(p[n + 1]) : std::nullopt;
        if (!i) return std::nullopt;
        if (v && *i >= array_size(k->at(*v, 0))) return std::nullopt;  // an element the values hold
        s.index = *i;
        s.parent = nullptr;  // an element has no present flag
        ++n;
        break;
      }
      default: return std::nullopt;  // text, words, booleans, whole numbers: through the document
    }
    if (last) return std::nullopt;
    o = &scenario_object(k->object);
  }
  return std::nullopt;
}

void add_scalars(const ScenarioObject& o, const std::string& prefix, std::vector<std::string>& out) {
  for (const ScenarioKey& k : o.keys) {
    const std::string path = prefix.empty() ? std::string(k.name) : prefix + "." + std::string(k.name);
    if (k.kind == KeyKind::object) add_scalars(scenario_object(k.object), path, out);
    if (k.kind == KeyKind::quantity || k.kind == KeyKind::quantity_or_word) out.push_back(path);
  }
}

}  // namespace

void ValueSetter::operator()(ScenarioValues& v, double si) const {
  if (parent) {
    const Slot at = parent->at(v, index);
    if (bool* const* present = std::get_if<bool*>(&at.to)) **present = true;
  }
  std::visit(Overload{[&](OptD* x) { *x = si; },
                      [&](NumberOrWord x) {
                        *x.number = si;
                        *x.word = false;
                      },
                      [&](std::optional<Vec3>* x) { (**x)[component] = si; }, [](auto) {}},
             key->at(v, index).to);
}

std::vector<std::string> scalar_value_paths() {
  std::vector<std::string> out;
  add_scalars(scenario_object(ScenarioObjectId::root), "", out);
  return out;
}

std::optional<Dim> path_dimension(std::string_view path) {
  const auto s = resolve(nullptr, path);
  return s ? std::optional<Dim>(s->dim) : std::nullopt;
}

std::optional<ValueSetter> value_setter(const ScenarioValues& v, std::string_view path) {
  // The rows hand out pointers into the values; nothing is written here.
  return resolve(const_cast<ScenarioValues*>(&v), path);
}

}  // namespace traj::io::detail
