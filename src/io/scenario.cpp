#include "traj/io/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "json_reader.hpp"
#include "scenario_detail.hpp"
#include "scenario_values.hpp"
#include "scenario_zero.hpp"
#include "traj/io/error.hpp"
#include "traj/io/limits.hpp"
#include "traj/io/scenario_keys.hpp"
#include "traj/io/tables.hpp"
#include "traj/flight_time.hpp"
#include "traj/solve.hpp"

namespace traj::io {

using detail::json;
using detail::Reader;

namespace {

void apply_override(json& doc, const Override& o) {
  json* node = &doc;
  json* parent = nullptr;  // the object holding the last key, if it is one
  std::string last;
  std::size_t start = 0;
  std::string walked;
  for (;;) {
    const std::size_t dot = o.path.find('.', start);
    const std::string part = o.path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw InputError(fmt::format("--set {}: empty key in path", o.path));
    const bool index = part.find_first_not_of("0123456789") == std::string::npos && part.size() < 9;
    json* next = nullptr;
    parent = nullptr;
    if (node->is_array() && index) {
      const std::size_t i = std::stoul(part);
      if (i > node->size()) throw InputError(fmt::format("--set {}: index {} past the end of {}", o.path, i, walked));
      if (i == node->size()) node->push_back(nullptr);
      next = &(*node)[i];
    } else if (node->is_object() || node->is_null()) {
      if (node->is_null()) *node = json::object();
      parent = node;
      last = part;
      next = &(*node)[part];
    } else {
      throw InputError(fmt::format("--set {}: {} is {}, not an object", o.path, walked, detail::describe(*node)));
    }
    walked = walked.empty() ? part : walked + "." + part;
    node = next;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  json value = json::parse(o.value, nullptr, false);
  if (value.is_discarded()) value = o.value;  // not JSON: a plain string ("30 deg", "english")
  // A file named on the command line is relative to the current directory, not to the scenario
  // file (docs/scenario-format.md, "Files"): found now, and given to the reader as absolute.
  if (value.is_string() && detail::names_file(o.path)) {
    const std::string& name = value.get_ref<const std::string&>();
    if (!name.empty() && std::filesystem::path(name).is_relative()) {
      value = std::filesystem::absolute(find_data_file(name, "")).lexically_normal().string();
    }
  }
  // key=null takes the key out (its default applies): null is no value in a scenario.
  if (value.is_null() && parent) {
    parent->erase(last);
    return;
  }
  *node = std::move(value);
}

std::string line_col(std::string_view text, std::size_t end);

std::string parse_error_message(std::string_view text, const json::parse_error& e, const std::string& name) {
  std::string what = e.what();
  if (const std::size_t p = what.find(": ", what.find("parse error")); p != std::string::npos) what = what.substr(p + 2);
  return fmt::format("{}:{}: malformed JSON: {}", name, line_col(text, e.byte == 0 ? 0 : e.byte - 1), what);
}

// Where byte `end` of `text` is: "line:col", both from 1.
std::string line_col(std::string_view text, std::size_t end) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < std::min(end, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return fmt::format("{}:{}", line, col);
}

// The DOM builder of parse_document: nlohmann's SAX events into a json
// value, as json::parse builds it, and a key that an object already holds is
// an error. The open objects and arrays are kept for the path of that error,
// which is only built when there is one.
class StrictDom {
 public:
  explicit StrictDom(json& root) : root_(root) {}

  bool null() { return value(nullptr); }
  bool boolean(bool v) { return value(v); }
  bool number_integer(json::number_integer_t v) { return value(v); }
  bool number_unsigned(json::number_unsigned_t v) { return value(v); }
  bool number_float(json::number_float_t v, const std::string&) { return value(v); }
  bool string(std::string& v) { return value(v); }
  bool binary(json::binary_t& v) { return value(std::move(v)); }
  bool start_object(std::size_t) {
    open_.push_back({place(json::value_t::object), nullptr});
    return true;
  }
  bool key(std::string& k);
  bool end_object() { return close(); }
  bool start_array(std::size_t) {
    open_.push_back({place(json::value_t::array), nullptr});
    return true;
  }
  bool end_array() { return close(); }
  template <class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception& e) {
    throw e;  // as json::parse: the parse_error (or out_of_range) caught by parse_document
  }

 private:
  struct Open {
    json* node;
    const std::string* key;  // objects: the key whose value is being read
  };
  template <class V>
  bool value(V&& v) {
    place(std::forward<V>(v));
    return true;
  }
  template <class V>
  json* place(V&& v) {
    if (open_.empty()) {
      root_ = json(std::forward<V>(v));
      return &root_;
    }
    Open& top = open_.back();
    if (top.node->is_array()) return &top.node->get_ref<json::array_t&>().emplace_back(std::forward<V>(v));
    *slot_ = json(std::forward<V>(v));
    return slot_;
  }
  bool close() {
    open_.pop_back();
    return true;
  }
  std::string path(std::string_view last) const;

  json& root_;
  std::vector<Open> open_;
  json* slot_ = nullptr;  // the value of the last key
};

struct DuplicateKey {
  std::string path;
};

bool StrictDom::key(std::string& k) {
  Open& top = open_.back();
  const auto [it, added] = top.node->get_ref<json::object_t&>().try_emplace(k);
  if (!added) throw DuplicateKey{path(k)};
  top.key = &it->first;
  slot_ = &it->second;
  return true;
}

// "launch.speed", "[2].wind[1]": the keys and indices of the open containers, then `last`.
std::string StrictDom::path(std::string_view last) const {
  std::string out;
  for (std::size_t i = 0; i + 1 < open_.size(); ++i) {
    const Open& o = open_[i];
    out = o.key ? detail::join_path(out, clip(*o.key))
                : fmt::format("{}[{}]", out, o.node->get_ref<const json::array_t&>().size() - 1);
  }
  return detail::join_path(out, clip(last));
}

}  // namespace

Override parse_override(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError(fmt::format("--set {}: expected key.path=value", text));
  }
  Override o{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
  check_key_path(o.path, fmt::format("--set {}", clip(text)));  // a typo is the option's, not the file's
  return o;
}

namespace detail {
json parse_document(std::string_view text, std::string_view source, std::size_t line) {
  // For messages only: no string is built for a document that parses.
  const auto name = [&]() { return line > 0 ? fmt::format("{}:{}", source, line) : std::string(source); };
  // JSON text has no NUL byte; one would end the document early in a C string.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    throw InputError(fmt::format("{}:{}: malformed JSON: a NUL byte", name(), line_col(text, nul)));
  }
  json doc;
  StrictDom dom(doc);
  try {
    json::sax_parse(text.begin(), text.end(), &dom);
    return doc;
  } catch (const DuplicateKey& d) {
    throw InputError(fmt::format("{}: {}: duplicate key (each key may appear once in an object)", name(), d.path));
  } catch (const json::parse_error& e) {
    throw InputError(parse_error_message(text, e, name()));
  } catch (const json::exception& e) {  // e.g. out_of_range: number overflow parsing '1e400'
    std::string what = e.what();
    if (const std::size_t p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    throw InputError(fmt::format("{}: malformed JSON: {}", name(), what));
  }
}
Scenario build_scenario(const json& j, const std::string& prefix, const SourceInfo& src, std::size_t index,
                        bool zero) {
  // traj's own outputs piped back in: say what they are rather than "unknown key".
  if (j.is_object() && j.contains("summary") && j.contains("trajectory")) {
    throw InputError("this is traj run's output (a \"summary\"/\"trajectory\" object), not a scenario");
  }
  if (j.is_object() && j.contains("status") && j.contains("solver") && !j.contains("launch")) {
    throw InputError("this is traj summary's output (a summary record), not a scenario");
  }
  auto values = std::make_shared<const ScenarioValues>(read_values(j, prefix, src, index));
  Scenario s = derive(*values);
  s.values = std::move(values);
  if (zero && s.values->launch.zero) (void)solve_zero(s);
  return s;
}
void apply_scenario_override(json& doc, const Override& o) { apply_override(doc, o); }
}  // namespace detail

std::vector<Scenario> parse_scenarios(std::string_view text, const SourceInfo& src,
                                      const std::vector<Override>& overrides) {
  json doc = detail::parse_document(text, src.name);
  std::vector<Scenario> out;
  try {
    if (doc.is_array()) {
      if (doc.empty()) throw InputError("empty batch: the array holds no scenarios");
      for (std::size_t i = 0; i < doc.size(); ++i) {
        for (const Override& o : overrides) apply_override(doc[i], o);
        out.push_back(detail::build_scenario(doc[i], fmt::format("[{}]", i), src, i));
      }
    } else {
      for (const Override& o : overrides) apply_override(doc, o);
      out.push_back(detail::build_scenario(doc, "", src, 0));
    }
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", src.name, e.what()), e.unreadable_file);
  }
  return out;
}

std::vector<Scenario> load_scenarios(const std::string& path, const std::vector<Override>& overrides) {
  SourceInfo src;
  src.name = path;
  if (path != "-") src.base_dir = std::filesystem::path(path).parent_path().string();
  return parse_scenarios(read_file(path), src, overrides);
}

namespace {
// The smallest 1-2-5 step (1, 2, 5, 10, 20, ...) not below x > 0.
double step_at_least(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= x) return m * decade;
  return 10.0 * decade;
}
}  // namespace

double default_interval(const Scenario& s) {
  const Problem& p = s.problem;
  // The closed form samples the whole flight; the integrator stops at max_time.
  const bool analytic = closed_form_applies(p) && !p.solver.force_numeric;
  double T = p.solver.max_time;
  const double flight = flight_time_estimate(p);
  T = analytic ? flight : std::min(T, flight);
  double step = 0.01;
  // The largest 1-2-5 step not above T/100: between 100 and 250 rows.
  if (const double raw = T / 100.0; raw >= std::numeric_limits<double>::min() && std::isfinite(raw)) {
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    step = decade;
    for (double m : {5.0, 2.0}) {
      if (m * decade <= raw) {
        step = m * decade;
        break;
      }
    }
  } else if (T > 0.0 && std::isfinite(T)) {
    step = T;  // a flight too short to divide: launch and impact rows only
  }
  // A drag run may last up to max_time: never more rows than the limit over that.
  const double bound = time_bound(s);
  if (std::isfinite(bound) && bound / step > kMaxRows - 2.0) step = step_at_least(bound / (kMaxRows - 2.0));
  return step;
}

}  // namespace traj::io
