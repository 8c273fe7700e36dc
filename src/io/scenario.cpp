#include "traj/io/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "json_reader.hpp"
#include "scenario_detail.hpp"
#include "scenario_values.hpp"
#include "traj/io/error.hpp"
#include "traj/io/limits.hpp"
#include "traj/io/tables.hpp"
#include "traj/flight_time.hpp"
#include "traj/solve.hpp"

namespace traj::io {

using detail::json;
using detail::Reader;

namespace {

void apply_override(json& doc, const Override& o) {
  json* node = &doc;
  std::size_t start = 0;
  std::string walked;
  for (;;) {
    const std::size_t dot = o.path.find('.', start);
    const std::string part = o.path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw InputError(fmt::format("--set {}: empty key in path", o.path));
    const bool index = part.find_first_not_of("0123456789") == std::string::npos && part.size() < 9;
    json* next = nullptr;
    if (node->is_array() && index) {
      const std::size_t i = std::stoul(part);
      if (i > node->size()) throw InputError(fmt::format("--set {}: index {} past the end of {}", o.path, i, walked));
      if (i == node->size()) node->push_back(nullptr);
      next = &(*node)[i];
    } else if (node->is_object() || node->is_null()) {
      if (node->is_null()) *node = json::object();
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

// The parser's walk, for duplicate keys: the open objects and arrays, the
// keys each object has seen, and the path to the current value.
struct Walk {
  struct Frame {
    bool object = true;
    std::vector<std::string> keys;  // objects: seen so far (small: a linear search)
    std::size_t index = 0;          // arrays: the element being read
  };
  std::vector<Frame> frames;

  std::string path(std::string_view last) const {
    std::string out;
    for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
      const Frame& f = frames[i];
      out = f.object ? detail::join_path(out, clip(f.keys.back())) : fmt::format("{}[{}]", out, f.index);
    }
    return detail::join_path(out, clip(last));
  }
  void value_done() {
    if (!frames.empty() && !frames.back().object) ++frames.back().index;
  }
};

struct DuplicateKey {
  std::string path;
};

}  // namespace

Override parse_override(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError(fmt::format("--set {}: expected key.path=value", text));
  }
  return Override{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

namespace detail {
json parse_document(std::string_view text, const std::string& name) {
  // JSON text has no NUL byte; one would end the document early in a C string.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    throw InputError(fmt::format("{}:{}: malformed JSON: a NUL byte", name, line_col(text, nul)));
  }
  Walk walk;
  const json::parser_callback_t strict = [&walk](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: walk.frames.push_back({true, {}, 0}); break;
      case json::parse_event_t::array_start: walk.frames.push_back({false, {}, 0}); break;
      case json::parse_event_t::key: {
        const std::string& k = parsed.get_ref<const std::string&>();
        auto& keys = walk.frames.back().keys;
        if (std::find(keys.begin(), keys.end(), k) != keys.end()) throw DuplicateKey{walk.path(k)};
        keys.push_back(k);
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        walk.frames.pop_back();
        walk.value_done();
        break;
      case json::parse_event_t::value: walk.value_done(); break;
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), strict);
  } catch (const DuplicateKey& d) {
    throw InputError(fmt::format("{}: {}: duplicate key (each key may appear once in an object)", name, d.path));
  } catch (const json::parse_error& e) {
    throw InputError(parse_error_message(text, e, name));
  } catch (const json::exception& e) {  // e.g. out_of_range: number overflow parsing '1e400'
    std::string what = e.what();
    if (const std::size_t p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    throw InputError(fmt::format("{}: malformed JSON: {}", name, what));
  }
}
Scenario build_scenario(const json& j, const std::string& prefix, const SourceInfo& src, std::size_t index) {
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
    throw InputError(fmt::format("{}: {}", src.name, e.what()));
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
  const bool analytic = closed_form_applies(p) && !s.force_numeric;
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
