#include "traj/io/writers.hpp"

#include "traj/io/columns.hpp"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

namespace traj::io {

namespace {

// Shortest round-trip form of a finite number; `missing` otherwise.
void num(std::string& out, double v, std::string_view missing) {
  if (std::isfinite(v)) {
    fmt::format_to(std::back_inserter(out), "{}", v == 0.0 ? 0.0 : v);  // no "-0"
  } else {
    out += missing;
  }
}

// A CSV field, quoted when it holds a comma, quote or newline.
void csv_field(std::string& out, std::string_view v) {
  if (v.find_first_of(",\"\n\r") == std::string_view::npos) {
    out += v;
    return;
  }
  out += '"';
  for (char ch : v) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
}

struct Conv {
  UnitSystem u;
  double len(double v) const { return from_si(v, Dim::length, u); }
  double spd(double v) const { return from_si(v, Dim::speed, u); }
  double acc(double v) const { return from_si(v, Dim::acceleration, u); }
  double mass(double v) const { return from_si(v, Dim::mass, u); }
  double force(double v) const { return from_si(v, Dim::force, u); }
};

// Writes "key":value pairs for one JSON object.
class JsonObject {
 public:
  explicit JsonObject(std::string& out) : out_(out) { out_ += '{'; }
  void key(std::string_view k) {
    if (!first_) out_ += ',';
    first_ = false;
    append_json_string(out_, k);
    out_ += ':';
  }
  void number(std::string_view k, double v) {
    key(k);
    num(out_, v, "null");
  }
  void integer(std::string_view k, long v) {
    key(k);
    fmt::format_to(std::back_inserter(out_), "{}", v);
  }
  void string(std::string_view k, std::string_view v) {
    key(k);
    append_json_string(out_, v);
  }
  void close() { out_ += '}'; }

 private:
  std::string& out_;
  bool first_ = true;
};

void state_fields(JsonObject& o, const Conv& c, const StateVec& x) {
  o.number("x", c.len(x[0]));
  o.number("y", c.len(x[1]));
  o.number("z", c.len(x[2]));
  o.number("vx", c.spd(x[3]));
  o.number("vy", c.spd(x[4]));
  o.number("vz", c.spd(x[5]));
  o.number("speed", c.spd(velocity(x).norm()));
}

// Spin: the lift model, S at launch, and which model's C_D is in use when it replaces drag.cd.
void spin_fields(JsonObject& o, const Problem& p, const Summary& sum) {
  o.string("spin_model", lift_model_name(p.spin->model));
  o.number("spin_factor", sum.launch_spin_factor.value_or(NAN));
  if (sum.cd_model) o.string("cd_model", *sum.cd_model);
}

// liftoff_time, burnout {time, speed, altitude, mass}, rail_exit {time, speed}, total_impulse, propellant_mass.
void rocket_fields(std::string& out, JsonObject& o, const Conv& c, const RocketSummary& r) {
  if (r.liftoff_time) o.number("liftoff_time", *r.liftoff_time);
  if (r.burnout) {
    o.key("burnout");
    JsonObject b(out);
    b.number("time", r.burnout->t);
    b.number("speed", c.spd(velocity(r.burnout->x).norm()));
    b.number("altitude", c.len(r.burnout->x[1]));
    b.number("x", c.len(r.burnout->x[0]));
    b.number("mass", c.mass(r.burnout->x[6]));
    b.close();
  }
  if (r.rail_exit) {
    o.key("rail_exit");
    JsonObject e(out);
    e.number("time", r.rail_exit->t);
    e.number("speed", c.spd(velocity(r.rail_exit->x).norm()));
    e.close();
  }
  o.number("total_impulse", c.force(r.total_impulse));  // N s | lb s
  o.number("propellant_mass", c.mass(r.propellant_mass));
}

void summary_object(std::string& out, const Scenario& s, const Summary& sum) {
  const Conv c{s.units};
  JsonObject o(out);
  o.string("name", s.name);
  o.string("status", to_string(sum.status));
  o.string("solver", sum.solver);
  o.string("units", to_string(s.units));
  o.string("case", to_string(s.launch_case));
  o.number("time_of_flight", sum.time_of_flight);
  o.number("range", c.len(sum.range));
  o.key("apex");
  {
    JsonObject a(out);
    a.number("time", sum.apex.t);
    a.number("height", c.len(sum.apex.x[1]));
    a.number("x", c.len(sum.apex.x[0]));
    a.number("z", c.len(sum.apex.x[2]));
    a.close();
  }
  o.key("impact");
  {
    JsonObject i(out);
    i.number("time", sum.impact.t);
    state_fields(i, c, sum.impact.x);
    i.number("angle_deg", impact_angle_deg(velocity(sum.impact.x)));
    i.close();
  }
  o.number("max_speed", c.spd(sum.max_speed));
  if (sum.solver == "numeric") o.number("max_acceleration", c.acc(sum.max_acceleration));
  o.integer("steps", sum.steps);
  o.integer("rhs_evals", sum.rhs_evals);
  if (sum.terminal_velocity) o.number("terminal_velocity", c.spd(*sum.terminal_velocity));
  if (s.problem.spin) spin_fields(o, s.problem, sum);
  if (sum.rocket) rocket_fields(out, o, c, *sum.rocket);
  o.close();
}

}  // namespace

void append_json_string(std::string& out, std::string_view s) {
  out += '"';
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (u < 0x20) {
          fmt::format_to(std::back_inserter(out), "\\u{:04x}", u);
        } else {
          out += ch;
        }
    }
  }
  out += '"';
}

Columns Columns::of(const Scenario& s) {
  Columns c;
  const auto cols = trajectory_columns();
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i].available(s)) c.mask |= 1u << i;
  return c;
}

Columns Columns::all() {
  Columns c;
  c.mask = (1u << trajectory_columns().size()) - 1u;
  return c;
}

std::string trajectory_csv_header(const Columns& c, bool scenario_column) {
  std::string h;
  const auto cols = trajectory_columns();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (!(c.mask >> i & 1u)) continue;
    if (!h.empty()) h += ',';
    h += cols[i].name;
  }
  if (scenario_column) h += ",scenario";
  h += '\n';
  return h;
}

void append_trajectory_csv_row(std::string& out, const Scenario& s, const Columns& c, const Sample& row,
                               bool scenario_column) {
  const auto cols = trajectory_columns();
  bool first = true;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (!(c.mask >> i & 1u)) continue;
    if (!first) out += ',';
    first = false;
    num(out, column_value(cols[i], row, s.units), "");
  }
  if (scenario_column) {
    out += ',';
    csv_field(out, s.name);
  }
  out += '\n';
}

void append_run_json(std::string& out, const Scenario& s, const Summary& sum, const std::vector<Sample>& rows) {
  const Columns c = Columns::of(s);
  const auto cols = trajectory_columns();
  out += "{\"summary\":";
  summary_object(out, s, sum);
  out += ",\"trajectory\":[";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (r) out += ',';
    JsonObject o(out);
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (c.mask >> i & 1u) o.number(cols[i].name, column_value(cols[i], rows[r], s.units));
    o.close();
  }
  out += "]}\n";
}

void append_summary_json(std::string& out, const Scenario& s, const Summary& sum) {
  summary_object(out, s, sum);
  out += '\n';
}

std::string summary_csv_header() {
  return "name,status,solver,units,case,time_of_flight,range,apex_time,apex_height,apex_x,apex_z,"
         "impact_time,impact_x,impact_y,impact_z,impact_vx,impact_vy,impact_vz,impact_speed,impact_angle_deg,"
         "max_speed,steps,rhs_evals,terminal_velocity,spin_factor,max_acceleration,"
         "liftoff_time,burnout_time,burnout_speed,burnout_altitude,burnout_mass,total_impulse\n";
}

void append_summary_csv(std::string& out, const Scenario& s, const Summary& sum) {
  const Conv c{s.units};
  csv_field(out, s.name);
  fmt::format_to(std::back_inserter(out), ",{},{},{},{}", to_string(sum.status), sum.solver,
                 to_string(s.units), to_string(s.launch_case));
  const StateVec& x = sum.impact.x;
  const double vals[] = {sum.time_of_flight, c.len(sum.range), sum.apex.t, c.len(sum.apex.x[1]),
                         c.len(sum.apex.x[0]), c.len(sum.apex.x[2]), sum.impact.t, c.len(x[0]), c.len(x[1]),
                         c.len(x[2]), c.spd(x[3]), c.spd(x[4]), c.spd(x[5]), c.spd(velocity(x).norm()),
                         impact_angle_deg(velocity(x)), c.spd(sum.max_speed)};
  for (double v : vals) {
    out += ',';
    num(out, v, "");
  }
  fmt::format_to(std::back_inserter(out), ",{},{},", sum.steps, sum.rhs_evals);
  if (sum.terminal_velocity) num(out, c.spd(*sum.terminal_velocity), "");
  out += ',';
  if (sum.launch_spin_factor) num(out, *sum.launch_spin_factor, "");
  out += ',';
  if (sum.solver == "numeric") num(out, c.acc(sum.max_acceleration), "");
  // Rocket fields (empty without a rocket, or when the run ended before the event).
  const RocketSummary* r = sum.rocket ? &*sum.rocket : nullptr;
  out += ',';
  if (r && r->liftoff_time) num(out, *r->liftoff_time, "");
  const EventPoint* b = r && r->burnout ? &*r->burnout : nullptr;
  const double burnout[] = {b ? b->t : NAN, b ? c.spd(velocity(b->x).norm()) : NAN, b ? c.len(b->x[1]) : NAN,
                            b ? c.mass(b->x[6]) : NAN};
  for (double v : burnout) {
    out += ',';
    num(out, v, "");
  }
  out += ',';
  if (r) num(out, c.force(r->total_impulse), "");
  out += '\n';
}

}  // namespace traj::io
