#include "traj/io/writers.hpp"

#include "column_list.hpp"
#include "traj/io/columns.hpp"
#include "traj/io/error.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <variant>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace traj::io {

namespace {

std::atomic<int> g_digits{0};  // set_significant_digits; 0: shortest round-trip
std::atomic<bool> g_pretty{false};  // set_pretty_json

struct Conv {
  UnitSystem u;
  double len(double v) const { return from_si(v, Dim::length, u); }
  double spd(double v) const { return from_si(v, Dim::speed, u); }
  double acc(double v) const { return from_si(v, Dim::acceleration, u); }
  double mass(double v) const { return from_si(v, Dim::mass, u); }
  double force(double v) const { return from_si(v, Dim::force, u); }
};

// The summary CSV: one row per column, so the header and the rows come from
// the same list and cannot drift apart. A value is a number (empty when not
// finite), an integer, a text, or empty (std::monostate: the field does not
// apply, e.g. rocket fields without a rocket).
using CsvValue = std::variant<std::monostate, double, long, std::string_view>;

// Figures of an event (apex, impact, final state) in output units.
template <int I>  // position (I = 0-2) or velocity (3-5) component
double component(const EventPoint& e, const Conv& c) {
  return I < 3 ? c.len(e.x[I]) : c.spd(e.x[I]);
}
double time_of(const EventPoint& e, const Conv&) { return e.t; }
double speed_of(const EventPoint& e, const Conv& c) { return c.spd(velocity(e.x).norm()); }
double angle_of(const EventPoint& e, const Conv&) { return impact_angle_deg(velocity(e.x)); }

struct SummaryRow {
  const Scenario& s;
  const Summary& sum;
  Conv c;
  const EventPoint* burnout() const { return sum.rocket && sum.rocket->burnout ? &*sum.rocket->burnout : nullptr; }
  // A figure of the apex or the impact (empty when there is none), or of the final state.
  using Figure = double (*)(const EventPoint&, const Conv&);
  CsvValue apex(Figure f) const { return sum.apex ? CsvValue(f(*sum.apex, c)) : CsvValue(); }
  CsvValue impact(Figure f) const { return sum.impact ? CsvValue(f(*sum.impact, c)) : CsvValue(); }
  CsvValue end(Figure f) const { return f(sum.final_state, c); }
};
struct SummaryColumn {
  std::string_view name;
  Dim dim;  // of a number: its unit in the header with --header-units
  CsvValue (*value)(const SummaryRow&);
};

const std::array kSummaryColumns{
    SummaryColumn{"name", Dim::none, [](const SummaryRow& r) -> CsvValue { return std::string_view(r.s.name); }},
    SummaryColumn{"status", Dim::none, [](const SummaryRow& r) -> CsvValue { return to_string(r.sum.status); }},
    SummaryColumn{"solver", Dim::none, [](const SummaryRow& r) -> CsvValue { return std::string_view(r.sum.solver); }},
    SummaryColumn{"units", Dim::none, [](const SummaryRow& r) -> CsvValue { return to_string(r.s.units); }},
    SummaryColumn{"case", Dim::none, [](const SummaryRow& r) -> CsvValue { return to_string(r.s.launch_case); }},
    SummaryColumn{"time_of_flight", Dim::time,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.sum.time_of_flight) return {};
                    return *r.sum.time_of_flight;
                  }},
    SummaryColumn{"range", Dim::length,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.sum.range) return {};
                    return r.c.len(*r.sum.range);
                  }},
    SummaryColumn{"apex_time", Dim::time, [](const SummaryRow& r) { return r.apex(time_of); }},
    SummaryColumn{"apex_height", Dim::length, [](const SummaryRow& r) { return r.apex(component<1>); }},
    SummaryColumn{"apex_x", Dim::length, [](const SummaryRow& r) { return r.apex(component<0>); }},
    SummaryColumn{"apex_z", Dim::length, [](const SummaryRow& r) { return r.apex(component<2>); }},
    SummaryColumn{"impact_time", Dim::time, [](const SummaryRow& r) { return r.impact(time_of); }},
    SummaryColumn{"impact_x", Dim::length, [](const SummaryRow& r) { return r.impact(component<0>); }},
    SummaryColumn{"impact_y", Dim::length, [](const SummaryRow& r) { return r.impact(component<1>); }},
    SummaryColumn{"impact_z", Dim::length, [](const SummaryRow& r) { return r.impact(component<2>); }},
    SummaryColumn{"impact_vx", Dim::speed, [](const SummaryRow& r) { return r.impact(component<3>); }},
    SummaryColumn{"impact_vy", Dim::speed, [](const SummaryRow& r) { return r.impact(component<4>); }},
    SummaryColumn{"impact_vz", Dim::speed, [](const SummaryRow& r) { return r.impact(component<5>); }},
    SummaryColumn{"impact_speed", Dim::speed, [](const SummaryRow& r) { return r.impact(speed_of); }},
    SummaryColumn{"impact_angle_deg", Dim::angle, [](const SummaryRow& r) { return r.impact(angle_of); }},
    SummaryColumn{"max_speed", Dim::speed, [](const SummaryRow& r) -> CsvValue { return r.c.spd(r.sum.max_speed); }},
    SummaryColumn{"steps", Dim::none, [](const SummaryRow& r) -> CsvValue { return static_cast<long>(r.sum.steps); }},
    SummaryColumn{"rhs_evals", Dim::none, [](const SummaryRow& r) -> CsvValue { return static_cast<long>(r.sum.rhs_evals); }},
    SummaryColumn{"terminal_velocity", Dim::speed,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.sum.terminal_velocity) return {};
                    return r.c.spd(*r.sum.terminal_velocity);
                  }},
    SummaryColumn{"spin_factor", Dim::none,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.sum.launch_spin_factor) return {};
                    return *r.sum.launch_spin_factor;
                  }},
    SummaryColumn{"max_acceleration", Dim::acceleration,
                  [](const SummaryRow& r) -> CsvValue {
                    if (r.sum.solver != "numeric") return {};
                    return r.c.acc(r.sum.max_acceleration);
                  }},
    // Rocket fields: empty without a rocket, or when the run ended before the event.
    SummaryColumn{"liftoff_time", Dim::time,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.sum.rocket || !r.sum.rocket->liftoff_time) return {};
                    return *r.sum.rocket->liftoff_time;
                  }},
    SummaryColumn{"burnout_time", Dim::time,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.burnout()) return {};
                    return r.burnout()->t;
                  }},
    SummaryColumn{"burnout_speed", Dim::speed,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.burnout()) return {};
                    return r.c.spd(velocity(r.burnout()->x).norm());
                  }},
    SummaryColumn{"burnout_altitude", Dim::length,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.burnout()) return {};
                    return r.c.len(r.burnout()->x[1]);
                  }},
    SummaryColumn{"burnout_mass", Dim::mass,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.burnout()) return {};
                    return r.c.mass(r.burnout()->x[6]);
                  }},
    SummaryColumn{"total_impulse", Dim::impulse,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.sum.rocket) return {};
                    return r.c.force(r.sum.rocket->total_impulse);
                  }},
    SummaryColumn{"max_mach", Dim::none,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.sum.max_mach) return {};
                    return *r.sum.max_mach;
                  }},
    // The state where the run ended, always there; last, so the columns before keep their places.
    SummaryColumn{"final_time", Dim::time, [](const SummaryRow& r) { return r.end(time_of); }},
    SummaryColumn{"final_x", Dim::length, [](const SummaryRow& r) { return r.end(component<0>); }},
    SummaryColumn{"final_y", Dim::length, [](const SummaryRow& r) { return r.end(component<1>); }},
    SummaryColumn{"final_z", Dim::length, [](const SummaryRow& r) { return r.end(component<2>); }},
    SummaryColumn{"final_vx", Dim::speed, [](const SummaryRow& r) { return r.end(component<3>); }},
    SummaryColumn{"final_vy", Dim::speed, [](const SummaryRow& r) { return r.end(component<4>); }},
    SummaryColumn{"final_vz", Dim::speed, [](const SummaryRow& r) { return r.end(component<5>); }},
    SummaryColumn{"final_speed", Dim::speed, [](const SummaryRow& r) { return r.end(speed_of); }},
    // Twist fields: empty without body.twist (or without drag).
    SummaryColumn{"stability_factor", Dim::none,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.sum.stability_factor) return {};
                    return *r.sum.stability_factor;
                  }},
    SummaryColumn{"spin_drift", Dim::length,
                  [](const SummaryRow& r) -> CsvValue {
                    if (!r.sum.spin_drift) return {};
                    return r.c.len(*r.sum.spin_drift);
                  }},
};

void state_fields(JsonWriter& j, const Conv& c, const StateVec& x) {
  j.field("x", c.len(x[0]));
  j.field("y", c.len(x[1]));
  j.field("z", c.len(x[2]));
  j.field("vx", c.spd(x[3]));
  j.field("vy", c.spd(x[4]));
  j.field("vz", c.spd(x[5]));
  j.field("speed", c.spd(velocity(x).norm()));
}

// Spin: the lift model, S at launch, and which model's C_D is in use when it replaces drag.cd.
void spin_fields(JsonWriter& j, const Problem& p, const Summary& sum) {
  j.field("spin_model", lift_model_name(p.spin->model));
  j.field("spin_factor", sum.launch_spin_factor.value_or(NAN));
  if (sum.cd_model) j.field("cd_model", *sum.cd_model);
}

// An event's {time, speed, altitude, x, mass}.
void stage_event(JsonWriter& j, const Conv& c, std::string_view key, const std::optional<EventPoint>& e) {
  j.key(key);
  if (!e) {
    j.value(nullptr);
    return;
  }
  j.begin_object();
  j.field("time", e->t);
  j.field("speed", c.spd(velocity(e->x).norm()));
  j.field("altitude", c.len(e->x[1]));
  j.field("x", c.len(e->x[0]));
  j.field("mass", c.mass(e->x[6]));
  j.end_object();
}

// Several stages: each one's ignition, burnout and separation (null when the
// run ended first), and each tracked spent stage's landing.
void stage_fields(JsonWriter& j, const Conv& c, const Problem& p, const RocketSummary& r) {
  j.key("stages").begin_array();
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    const StageSummary& st = r.stages[i];
    j.begin_object();
    j.field("stage", i + 1);
    if (!p.rocket->stages[i].motor_name.empty()) j.field("motor", p.rocket->stages[i].motor_name);
    stage_event(j, c, "ignition", st.ignition);
    stage_event(j, c, "burnout", st.burnout);
    if (i + 1 < r.stages.size()) stage_event(j, c, "separation", st.separation);
    j.end_object();
  }
  j.end_array();
  if (!p.rocket->track_spent_stages) return;
  j.key("spent_stages").begin_array();
  for (const SpentStage& sp : r.spent_stages) {
    j.begin_object();
    j.field("stage", sp.stage);
    j.field("mass", c.mass(sp.mass));
    j.field("status", to_string(sp.status));
    j.key("landing");
    if (sp.landing) {
      j.begin_object();
      j.field("time", sp.landing->t);
      state_fields(j, c, sp.landing->x);
      j.field("drift", c.len(sp.drift.value_or(NAN)));  // horizontal distance from the launch point
      j.end_object();
    } else {
      j.value(nullptr);
    }
    j.end_object();
  }
  j.end_array();
}

// liftoff_time, burnout {time, speed, altitude, x, mass} (the last stage's), rail_exit {time, speed},
// total_impulse, propellant_mass (all stages); with several stages, stages and spent_stages.
void rocket_fields(JsonWriter& j, const Conv& c, const Problem& p, const RocketSummary& r) {
  if (r.liftoff_time) j.field("liftoff_time", *r.liftoff_time);
  if (r.burnout) stage_event(j, c, "burnout", r.burnout);
  if (r.rail_exit) {
    j.key("rail_exit").begin_object();
    j.field("time", r.rail_exit->t);
    j.field("speed", c.spd(velocity(r.rail_exit->x).norm()));
    j.end_object();
  }
  j.field("total_impulse", c.force(r.total_impulse));  // N s | lb s
  j.field("propellant_mass", c.mass(r.propellant_mass));
  if (r.stages.size() > 1) stage_fields(j, c, p, r);
}

// The summary's fields, into the object `j` has open.
void summary_fields(JsonWriter& j, const Scenario& s, const Summary& sum) {
  const Conv c{s.units};
  j.field("name", s.name);
  j.field("status", to_string(sum.status));
  j.field("solver", sum.solver);
  j.field("units", to_string(s.units));
  j.field("case", to_string(s.launch_case));
  // Without an impact: time_of_flight, range and impact are null; without an apex, apex is.
  j.field("time_of_flight", sum.time_of_flight);
  j.field("range", sum.range ? std::optional<double>(c.len(*sum.range)) : std::nullopt);
  j.key("apex");
  if (sum.apex) {
    j.begin_object();
    j.field("time", sum.apex->t);
    j.field("height", c.len(sum.apex->x[1]));
    j.field("x", c.len(sum.apex->x[0]));
    j.field("z", c.len(sum.apex->x[2]));
    j.end_object();
  } else {
    j.value(nullptr);
  }
  j.key("impact");
  if (sum.impact) {
    j.begin_object();
    j.field("time", sum.impact->t);
    state_fields(j, c, sum.impact->x);
    j.field("angle_deg", impact_angle_deg(velocity(sum.impact->x)));
    if (sum.range) j.field("drift", c.len(*sum.range));  // horizontal distance from the launch point
    j.end_object();
  } else {
    j.value(nullptr);
  }
  j.key("final").begin_object();
  j.field("time", sum.final_state.t);
  state_fields(j, c, sum.final_state.x);
  j.end_object();
  j.field("max_speed", c.spd(sum.max_speed));
  if (sum.solver == "numeric") j.field("max_acceleration", c.acc(sum.max_acceleration));
  j.field("steps", sum.steps);
  j.field("rhs_evals", sum.rhs_evals);
  if (sum.terminal_velocity) j.field("terminal_velocity", c.spd(*sum.terminal_velocity));
  if (sum.max_mach) j.field("max_mach", *sum.max_mach);
  if (sum.stability_factor) j.field("stability_factor", *sum.stability_factor);
  if (sum.spin_drift) j.field("spin_drift", c.len(*sum.spin_drift));
  if (s.problem.spin) spin_fields(j, s.problem, sum);
  if (sum.rocket) rocket_fields(j, c, s.problem, *sum.rocket);
  // The flight's events in time order; a device that never deployed has null figures.
  j.key("events").begin_array();
  for (const FlightEvent& e : sum.events) {
    j.begin_object();
    j.field("name", e.name);
    j.field("time", e.point ? std::optional<double>(e.point->t) : std::nullopt);
    j.field("altitude", e.point ? std::optional<double>(c.len(e.point->x[1])) : std::nullopt);
    j.field("speed", e.point ? std::optional<double>(c.spd(velocity(e.point->x).norm())) : std::nullopt);
    j.end_object();
  }
  j.end_array();
}

// The varied values of a sweep point as the leading fields: "launch.angle":30,...
void value_fields(JsonWriter& j, const std::vector<std::string>& keys, const std::vector<double>& values) {
  for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i) j.field(keys[i], values[i]);
}

}  // namespace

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

std::string trajectory_csv_header(const Columns& c, bool scenario_column, std::optional<UnitSystem> units) {
  std::string h;
  const auto cols = trajectory_columns();
  for (int i : c.order(scenario_column)) {
    if (!h.empty()) h += ',';
    if (i == Columns::kScenario) {
      h += "scenario";
    } else if (i == Columns::kEvent) {
      h += "event";
    } else {
      const TrajectoryColumn& col = cols[static_cast<std::size_t>(i)];
      h += units ? column_header(col.name, col.dim, *units) : std::string(col.name);
    }
  }
  h += '\n';
  return h;
}

void append_trajectory_csv_row(std::string& out, const Scenario& s, const Columns& c, const Sample& row,
                               bool scenario_column) {
  const auto cols = trajectory_columns();
  bool first = true;
  for (int i : c.order(scenario_column)) {
    if (!first) out += ',';
    first = false;
    if (i == Columns::kScenario) {
      append_csv_field(out, s.name);
    } else if (i == Columns::kEvent) {
      append_csv_field(out, row.event);
    } else {
      append_number(out, column_value(cols[static_cast<std::size_t>(i)], row, s.units), "");
    }
  }
  out += '\n';
}

void append_run_json(std::string& out, const Scenario& s, const Summary& sum, const std::vector<Sample>& rows,
                     const Columns* picked) {
  const std::vector<int> order = picked ? picked->order(false) : Columns::of(s).order(false);
  const auto cols = trajectory_columns();
  JsonWriter j(out);
  j.begin_object().key("summary").begin_object();
  summary_fields(j, s, sum);
  j.end_object().key("trajectory").begin_array();
  for (const Sample& row : rows) {
    j.begin_object();
    for (int i : order) {
      if (i == Columns::kEvent) {
        if (!row.event.empty()) j.field("event", row.event);
      } else if (i >= 0) {
        const TrajectoryColumn& col = cols[static_cast<std::size_t>(i)];
        j.field(col.name, column_value(col, row, s.units));
      }
    }
    j.end_object();
  }
  j.end_array().end_object();
  out += '\n';
}

void append_summary_json(std::string& out, const Scenario& s, const Summary& sum) {
  JsonWriter j(out);
  j.begin_object();
  summary_fields(j, s, sum);
  j.end_object();
  out += '\n';
}

void append_summary_json(std::string& out, const Scenario& s, const Summary& sum,
                         const std::vector<std::string>& value_keys, const std::vector<double>& values) {
  JsonWriter j(out);
  j.begin_object();
  value_fields(j, value_keys, values);
  summary_fields(j, s, sum);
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

std::string summary_csv_header(std::optional<UnitSystem> units) {
  std::string h;
  for (const SummaryColumn& col : kSummaryColumns) {
    if (!h.empty()) h += ',';
    h += units ? column_header(col.name, col.dim, *units) : std::string(col.name);
  }
  h += '\n';
  return h;
}

void append_summary_csv(std::string& out, const Scenario& s, const Summary& sum) {
  const SummaryRow row{s, sum, Conv{s.units}};
  bool first = true;
  for (const SummaryColumn& col : kSummaryColumns) {
    if (!first) out += ',';
    first = false;
    const CsvValue v = col.value(row);
    if (const auto* d = std::get_if<double>(&v)) {
      append_number(out, *d, "");
    } else if (const auto* n = std::get_if<long>(&v)) {
      const fmt::format_int text(*n);
      out.append(text.data(), text.size());
    } else if (const auto* t = std::get_if<std::string_view>(&v)) {
      append_csv_field(out, *t);
    }  // std::monostate: an empty field
  }
  out += '\n';
}

}  // namespace traj::io
