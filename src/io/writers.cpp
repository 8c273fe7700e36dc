#include "traj/io/writers.hpp"

#include "column_list.hpp"
#include "records.hpp"
#include "traj/io/columns.hpp"
#include "traj/io/error.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace traj::io {

namespace {

std::atomic<int> g_digits{0};  // set_significant_digits; 0: shortest round-trip
std::atomic<bool> g_pretty{false};  // set_pretty_json

// The varied values of a sweep point as the leading fields: "launch.angle":30,...
void value_fields(JsonWriter& j, const std::vector<std::string>& keys, const std::vector<double>& values) {
  for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i) j.field(keys[i], values[i]);
}

}  // namespace

std::string_view to_string(SolverKind k) {
  switch (k) {
    case SolverKind::analytic: return "analytic";
    case SolverKind::numeric: return "numeric";
  }
  return "unknown";
}

void append_csv_field(std::string& out, std::string_view v) {
  const auto special = [](char ch) {
    const auto u = static_cast<unsigned char>(ch);
    return u < 0x20 || u == 0x7f || ch == ',' || ch == '"';
  };
  if (std::none_of(v.begin(), v.end(), special)) {
    out += v;
    return;
  }
  const std::string text = one_line(v);  // control characters as \n, \t, \xNN: no raw NUL, one record a line
  if (text.find_first_of(",\"") == std::string::npos) {
    out += text;
    return;
  }
  out += '"';
  for (char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
}

void set_significant_digits(int digits) {
  if (digits < 0 || digits > 17) throw std::invalid_argument("significant digits: 0 (shortest) or 1..17");
  g_digits.store(digits, std::memory_order_relaxed);
}

int significant_digits() { return g_digits.load(std::memory_order_relaxed); }

void append_number(std::string& out, double v, std::string_view if_not_finite, int digits) {
  if (!std::isfinite(v)) {
    out += if_not_finite;
    return;
  }
  if (v == 0.0) v = 0.0;  // no "-0"
  if (digits < 0) digits = significant_digits();
  // Compiled format strings: the same fmt writer as "{}" (so the same text), without
  // parsing the format string for every number; into a local buffer, then one append.
  char buf[64];
  const char* end = digits == 0 ? fmt::format_to(buf, FMT_COMPILE("{}"), v)
                                : fmt::format_to(buf, FMT_COMPILE("{:.{}g}"), v, digits);
  out.append(buf, static_cast<std::size_t>(end - buf));
}

namespace {
bool plain_char(char ch) { return static_cast<unsigned char>(ch) >= 0x20 && ch != '"' && ch != '\\'; }

// Short text quoted, between `head` and `tail` (a few characters each), in
// one append; false (and nothing written) when the text is long or needs an escape.
constexpr std::size_t kShortText = 64;
bool append_quoted_short(std::string& out, std::string_view s, std::string_view head = {}, std::string_view tail = {}) {
  if (s.size() > kShortText) return false;
  char buf[kShortText + 16];
  std::size_t n = 0;
  for (const char ch : head) buf[n++] = ch;
  buf[n++] = '"';
  for (const char ch : s) {
    if (!plain_char(ch)) return false;
    buf[n++] = ch;
  }
  buf[n++] = '"';
  for (const char ch : tail) buf[n++] = ch;
  out.append(buf, n);
  return true;
}
}  // namespace

void append_json_string(std::string& out, std::string_view s) {
  if (append_quoted_short(out, s)) return;
  out += '"';
  // Runs of characters that need no escape go in one append.
  const auto plain = plain_char;
  for (std::size_t i = 0; i < s.size();) {
    std::size_t j = i;
    while (j < s.size() && plain(s[j])) ++j;
    out.append(s.data() + i, j - i);
    if (j == s.size()) break;
    const char ch = s[j];
    const auto u = static_cast<unsigned char>(ch);
    i = j + 1;
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default: fmt::format_to(std::back_inserter(out), "\\u{:04x}", u);  // another control character
    }
  }
  out += '"';
}

void set_pretty_json(bool pretty) { g_pretty.store(pretty, std::memory_order_relaxed); }

JsonWriter::JsonWriter(std::string& out, bool exact)
    : out_(out), digits_(exact ? 0 : -1), pretty_(!exact && g_pretty.load(std::memory_order_relaxed)) {}

void JsonWriter::separate() {
  if (after_key_) {  // the value of a key: the comma went before the key
    after_key_ = false;
    return;
  }
  if (depth_ > 0) {
    const std::uint64_t bit = std::uint64_t{1} << (depth_ - 1);
    if (has_elements_ & bit) out_ += ',';
    has_elements_ |= bit;
    if (pretty_) {
      out_ += '\n';
      out_.append(2 * static_cast<std::size_t>(depth_), ' ');
    }
  }
}

void JsonWriter::open(char c) {
  separate();
  if (depth_ >= 64) throw std::logic_error("JsonWriter: nesting deeper than 64");
  out_ += c;
  ++depth_;
  has_elements_ &= ~(std::uint64_t{1} << (depth_ - 1));
}

void JsonWriter::close(char c) {
  if (depth_ == 0 || after_key_) throw std::logic_error("JsonWriter: unbalanced close");
  if (pretty_ && (has_elements_ >> (depth_ - 1) & 1u)) {  // an empty container stays "[]"
    out_ += '\n';
    out_.append(2 * static_cast<std::size_t>(depth_ - 1), ' ');
  }
  out_ += c;
  --depth_;
}

JsonWriter& JsonWriter::begin_object() {
  open('{');
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  close('}');
  return *this;
}
JsonWriter& JsonWriter::begin_array() {
  open('[');
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  close(']');
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view k) {
  if (!pretty_ && !after_key_ && depth_ > 0) {
    // The common case in one append: the comma (unless first), the key and the colon.
    const std::uint64_t bit = std::uint64_t{1} << (depth_ - 1);
    if (append_quoted_short(out_, k, (has_elements_ & bit) != 0 ? "," : "", ":")) {
      has_elements_ |= bit;
      after_key_ = true;
      return *this;
    }
  }
  separate();
  append_json_string(out_, k);
  out_ += pretty_ ? ": " : ":";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(double v) {
  separate();
  append_number(out_, v, "null", digits_);
  return *this;
}

JsonWriter& JsonWriter::value(std::optional<double> v) { return v ? value(*v) : value(nullptr); }

JsonWriter& JsonWriter::value(std::string_view v) {
  separate();
  append_json_string(out_, v);
  return *this;
}

JsonWriter& JsonWriter::value(bool v) {
  separate();
  out_ += v ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::value(std::nullptr_t) {
  separate();
  out_ += "null";
  return *this;
}

JsonWriter& JsonWriter::signed_value(std::int64_t v) {
  separate();
  const fmt::format_int text(v);
  out_.append(text.data(), text.size());
  return *this;
}

JsonWriter& JsonWriter::unsigned_value(std::uint64_t v) {
  separate();
  const fmt::format_int text(v);
  out_.append(text.data(), text.size());
  return *this;
}

Columns Columns::of(const Scenario& s) {
  Columns c;
  const auto cols = trajectory_columns();
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i].available(s)) c.mask |= 1u << i;
  c.event = s.problem.rocket.has_value() || !s.problem.recovery.empty();
  return c;
}

Columns Columns::all() {
  Columns c;
  c.mask = (1u << trajectory_columns().size()) - 1u;
  c.event = true;
  return c;
}

std::vector<int> Columns::order(bool scenario_column) const {
  if (!picked.empty()) return picked;
  std::vector<int> o;
  const auto cols = trajectory_columns();
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (mask >> i & 1u) o.push_back(static_cast<int>(i));
  if (scenario_column) o.push_back(kScenario);
  if (event) o.push_back(kEvent);
  return o;
}

void Columns::pick(std::string_view list, bool scenario_column) {
  const std::vector<int> available = order(scenario_column);
  const auto cols = trajectory_columns();
  auto name_of = [&](int i) -> std::string_view {
    return i == kScenario ? "scenario" : i == kEvent ? "event" : cols[static_cast<std::size_t>(i)].name;
  };
  std::string names;
  for (int i : available) names += fmt::format("{}{}", names.empty() ? "" : ",", name_of(i));
  picked = detail::pick_columns<int>(list, names, [&](std::string_view name) {
    int index = name == "scenario" ? kScenario : name == "event" ? kEvent : -3;
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (cols[i].name == name) index = static_cast<int>(i);
    if (std::find(available.begin(), available.end(), index) == available.end()) {
      std::string why = "unknown column";
      if (index >= 0 && !cols[static_cast<std::size_t>(index)].needs.empty()) {
        why = fmt::format("not in this output (it needs {})", cols[static_cast<std::size_t>(index)].needs);
      } else if (index != -3) {
        why = index == kScenario ? "not in this output (CSV with several scenarios only)" : "not in this output";
      }
      throw InputError(fmt::format("--columns: \"{}\": {}; available: {}", one_line(name), why, names));
    }
    return index;
  });
}

namespace {
// The columns of `c` as indices into detail::trajectory_fields().
std::vector<std::size_t> trajectory_picked(const Columns& c, bool scenario_column) {
  std::vector<std::size_t> out;
  for (int i : c.order(scenario_column)) {
    out.push_back(i == Columns::kScenario ? detail::trajectory_scenario_field()
                  : i == Columns::kEvent  ? detail::trajectory_event_field()
                                          : static_cast<std::size_t>(i));
  }
  return out;
}
}  // namespace

std::string trajectory_csv_header(const Columns& c, bool scenario_column, std::optional<UnitSystem> units) {
  std::string h;
  detail::append_csv_names<detail::TrajectoryRow>(h, detail::trajectory_fields(), trajectory_picked(c, scenario_column),
                                                  units);
  return h + '\n';
}

void append_trajectory_csv_row(std::string& out, const Scenario& s, const Columns& c, const Sample& row,
                               bool scenario_column) {
  detail::append_csv_row<detail::TrajectoryRow>(out, detail::trajectory_fields(), trajectory_picked(c, scenario_column),
                                                detail::TrajectoryRow{s, row}, s.units);
}

void append_run_json(std::string& out, const Scenario& s, const Summary& sum, const std::vector<Sample>& rows,
                     const Columns* picked) {
  const std::vector<std::size_t> order = trajectory_picked(picked ? *picked : Columns::of(s), false);
  JsonWriter j(out);
  j.begin_object().key("summary").begin_object();
  detail::write_summary_fields(j, s, sum);
  j.end_object().key("trajectory").begin_array();
  for (const Sample& row : rows) {
    detail::write_json_object<detail::TrajectoryRow>(j, detail::trajectory_fields(), order, detail::TrajectoryRow{s, row},
                                                     s.units);
  }
  j.end_array().end_object();
  out += '\n';
}

void append_summary_json(std::string& out, const Scenario& s, const Summary& sum) {
  JsonWriter j(out);
  j.begin_object();
  detail::write_summary_fields(j, s, sum);
  j.end_object();
  out += '\n';
}

void append_summary_json(std::string& out, const Scenario& s, const Summary& sum,
                         const std::vector<std::string>& value_keys, const std::vector<double>& values) {
  JsonWriter j(out);
  j.begin_object();
  value_fields(j, value_keys, values);
  detail::write_summary_fields(j, s, sum);
  j.end_object();
  out += '\n';
}

void append_point_error_json(std::string& out, const std::vector<std::string>& value_keys,
                             const std::vector<double>& values, std::size_t index, std::string_view error) {
  JsonWriter j(out);
  j.begin_object();
  value_fields(j, value_keys, values);
  j.field("index", index).field("status", "error").field("error", error);
  j.end_object();
  out += '\n';
}

}  // namespace traj::io
