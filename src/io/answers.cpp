// traj aim's and traj terminal's answers as field tables.
#include "traj/io/answers.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "fields.hpp"
#include "point_fields.hpp"
#include "traj/io/writers.hpp"
#include "traj/solve.hpp"

namespace traj::io {

namespace {

using detail::Field;
using detail::FieldValue;
using detail::Omitted;
using detail::or_null;

constexpr double kDeg = 180.0 / std::numbers::pi;  // deg per rad

// ---- traj terminal

constexpr double kMph = 0.44704;  // m/s per mile per hour (exact)
constexpr double kKmhPerMs = 3.6;  // km/h per m/s

struct TerminalRecord {
  double v;  // m/s
  UnitSystem u;
};
constexpr Field<TerminalRecord> kTerminal[] = {
    {.name = "terminal_velocity", .dim = Dim::speed, .get = [](const TerminalRecord& r) -> FieldValue { return r.v; }},
    {.name = "unit", .get = [](const TerminalRecord& r) -> FieldValue { return unit_symbol(Dim::speed, r.u); }},
    {.name = "mph", .get = [](const TerminalRecord& r) -> FieldValue { return r.v / kMph; }, .unit = "mph"},
    {.name = "km_h", .get = [](const TerminalRecord& r) -> FieldValue { return r.v * kKmhPerMs; }, .unit = "km/h"},
};

// ---- traj aim

// The flight that answers (it has an impact: the core returns only flights that reach the
// target plane): time_of_flight, impact {x, y, z, speed, angle_deg}, apex_height (null for a
// shot that never rises, aimed level or down at a lower target).
template <class R, const Summary& (*F)(const R&)>
struct Flight {
  static const EventPoint& hit(const R& r) { return F(r).impact ? *F(r).impact : F(r).final_state; }
  // The impact object's fields (point_fields.hpp) but its time and velocity components.
  static constexpr Field<R> kImpact[] = {
      detail::impact_field<R, hit>(detail::ImpactField::x),
      detail::impact_field<R, hit>(detail::ImpactField::y),
      detail::impact_field<R, hit>(detail::ImpactField::z),
      detail::impact_field<R, hit>(detail::ImpactField::speed),
      detail::impact_field<R, hit>(detail::ImpactField::angle_deg),
  };
  static FieldValue time_of_flight(const R& r) { return or_null(F(r).time_of_flight); }
  static FieldValue impact(const R&) { return true; }
  static FieldValue apex_height(const R& r) {
    return F(r).apex ? FieldValue(position(F(r).apex->x).y()) : FieldValue(nullptr);
  }
};

struct SolutionRecord {
  const AimSolution& a;
};
const Summary& solution_flight(const SolutionRecord& r) { return r.a.flight; }
using SolutionFlight = Flight<SolutionRecord, solution_flight>;
constexpr Field<SolutionRecord> kSolution[] = {
    {.name = "arc", .get = [](const SolutionRecord& r) -> FieldValue { return r.a.arc; }},
    {.name = "angle_deg", .get = [](const SolutionRecord& r) -> FieldValue { return r.a.angle * kDeg; }, .unit = "deg"},
    {.name = "azimuth_deg", .get = [](const SolutionRecord& r) -> FieldValue { return r.a.azimuth * kDeg; }, .unit = "deg"},
    {.name = "speed", .dim = Dim::speed, .get = [](const SolutionRecord& r) -> FieldValue { return r.a.speed; }},
    {.name = "miss", .dim = Dim::length, .get = [](const SolutionRecord& r) -> FieldValue { return r.a.miss; }},
    {.name = "time_of_flight", .dim = Dim::time, .get = SolutionFlight::time_of_flight},
    {.name = "impact", .get = SolutionFlight::impact, .group = SolutionFlight::kImpact},
    {.name = "apex_height", .dim = Dim::length, .get = SolutionFlight::apex_height},
};

const Summary& max_range_flight(const AimAnswer& a) { return a.max_range->flight; }
using MaxRangeFlight = Flight<AimAnswer, max_range_flight>;
// A figure of the --max-range flight, left out otherwise.
template <FieldValue (*F)(const AimAnswer&)>
FieldValue of_max_range(const AimAnswer& a) {
  return a.max_range ? F(a) : FieldValue(Omitted{});
}

const AimTarget& target_of(const AimAnswer& a) { return *a.target; }
// In the unit --target was written in.
double echo(const AimAnswer& a, double m) { return m / a.target_unit.per_unit; }
constexpr Field<AimAnswer> kTarget[] = {
    {.name = "x", .get = [](const AimAnswer& a) -> FieldValue { return echo(a, target_of(a).x); }},
    {.name = "y", .get = [](const AimAnswer& a) -> FieldValue { return echo(a, target_of(a).y); }},
    {.name = "z",
     .get = [](const AimAnswer& a) -> FieldValue {
       if (!target_of(a).z) return Omitted{};
       return echo(a, *target_of(a).z);
     }},
    {.name = "unit", .get = [](const AimAnswer& a) -> FieldValue { return std::string_view(a.target_unit.unit); }},
};

// The zero's figures, when one was found.
template <FieldValue (*F)(const ZeroSolution&, const AimAnswer&)>
FieldValue of_zero(const AimAnswer& a) {
  return a.zero_solution ? F(*a.zero_solution, a) : FieldValue(Omitted{});
}
FieldValue sight_angle_deg(const ZeroSolution& z, const AimAnswer&) { return z.sight_angle * kDeg; }
FieldValue sight_angle_moa(const ZeroSolution& z, const AimAnswer&) { return z.sight_angle * kDeg * 60.0; }
FieldValue look_angle_deg(const ZeroSolution&, const AimAnswer& a) { return a.s.problem.sight.look_angle * kDeg; }
FieldValue zero_miss(const ZeroSolution& z, const AimAnswer&) { return z.miss; }
// Aiming at the target plane: the change from the scenario's own elevation (+ up), to dial
// (rad; functions of each unit, since clang 14 takes no double template argument).
FieldValue correction(const ZeroSolution& z, const AimAnswer& a, double per_rad) {
  if (a.solve != "target") return Omitted{};
  return (z.angle - launch_polar(a.s.problem).angle) * per_rad;
}
FieldValue correction_moa(const ZeroSolution& z, const AimAnswer& a) {
  return correction(z, a, 180.0 * 60.0 / std::numbers::pi);
}
FieldValue correction_mil(const ZeroSolution& z, const AimAnswer& a) { return correction(z, a, 1000.0); }
FieldValue zero_time(const ZeroSolution& z, const AimAnswer&) { return z.at_zero.t; }
FieldValue max_range_distance(const AimAnswer& a) { return a.max_range->range; }
// The angle of the answer: the zero's or the maximum range's elevation.
FieldValue answer_angle(const AimAnswer& a) {
  if (a.zero_solution) return a.zero_solution->angle * kDeg;
  if (a.max_range) return a.max_range->angle * kDeg;
  return Omitted{};
}
// The speed of the answer: the zero's at its distance, or the launch speed of the maximum range.
FieldValue answer_speed(const AimAnswer& a) {
  if (a.zero_solution) return a.zero_solution->at_zero.speed;
  if (a.max_range) return launch_polar(a.s.problem).speed;
  return Omitted{};
}

constexpr Field<AimAnswer> kAim[] = {
    {.name = "name", .get = [](const AimAnswer& a) -> FieldValue { return std::string_view(a.s.name); }},
    {.name = "units", .get = [](const AimAnswer& a) -> FieldValue { return to_string(a.s.units); }},
    {.name = "solve",
     .get = [](const AimAnswer& a) -> FieldValue {
       if (a.solve.empty()) return Omitted{};
       return a.solve;
     }},
    {.name = "zero",
     .get = [](const AimAnswer& a) -> FieldValue {
       if (!a.zero) return Omitted{};
       return a.zero->echo();
     }},
    {.name = "zero_unit",
     .get = [](const AimAnswer& a) -> FieldValue {
       if (!a.zero) return Omitted{};
       return std::string_view(a.zero->unit);
     }},
    {.name = "target_distance",
     .dim = Dim::length,
     .get = [](const AimAnswer& a) -> FieldValue {
       if (a.solve != "target") return Omitted{};
       return *a.s.problem.target.distance;
     }},
    {.name = "target",
     .get = [](const AimAnswer& a) -> FieldValue {
       if (!a.target) return Omitted{};
       return true;
     },
     .group = kTarget},
    {.name = "status", .get = [](const AimAnswer& a) -> FieldValue { return a.status; }},
    {.name = "message",
     .get = [](const AimAnswer& a) -> FieldValue {
       if (a.message.empty()) return Omitted{};
       return std::string_view(a.message);
     }},
    {.name = "angle_deg", .get = answer_angle, .unit = "deg"},
    {.name = "sight_angle_deg", .get = of_zero<sight_angle_deg>, .unit = "deg"},
    {.name = "sight_angle_moa", .get = of_zero<sight_angle_moa>, .unit = "MOA"},
    {.name = "look_angle_deg", .get = of_zero<look_angle_deg>, .unit = "deg"},
    {.name = "correction_moa", .get = of_zero<correction_moa>, .unit = "MOA"},
    {.name = "correction_mil", .get = of_zero<correction_mil>, .unit = "mil"},
    {.name = "miss", .dim = Dim::length, .get = of_zero<zero_miss>},
    {.name = "time", .dim = Dim::time, .get = of_zero<zero_time>},
    {.name = "range", .dim = Dim::length, .get = of_max_range<max_range_distance>},
    {.name = "speed", .dim = Dim::speed, .get = answer_speed},
    {.name = "time_of_flight", .dim = Dim::time, .get = of_max_range<MaxRangeFlight::time_of_flight>},
    {.name = "impact", .get = of_max_range<MaxRangeFlight::impact>, .group = MaxRangeFlight::kImpact},
    {.name = "apex_height", .dim = Dim::length, .get = of_max_range<MaxRangeFlight::apex_height>},
    {.name = "solutions",
     .get = [](const AimAnswer& a) -> FieldValue {
       if (!a.result) return Omitted{};
       return true;
     },
     .list =
         [](JsonWriter& j, const AimAnswer& a) {
           j.begin_array();
           for (const AimSolution& s : a.result->solutions) {
             detail::write_json_object<SolutionRecord>(j, kSolution, SolutionRecord{s}, a.s.units);
           }
           j.end_array();
         }},
    // Angle mode: the best horizontal distance at this speed, and where it is reached.
    {.name = "max_range",
     .dim = Dim::length,
     .get = [](const AimAnswer& a) -> FieldValue {
       if (!a.result || a.solve != "angle") return Omitted{};
       return a.result->max_range;
     }},
    {.name = "max_range_angle_deg",
     .get = [](const AimAnswer& a) -> FieldValue {
       if (!a.result || a.solve != "angle") return Omitted{};
       return a.result->max_range_angle * kDeg;
     },
     .unit = "deg"},
};

}  // namespace

namespace {
// A length for a message: 0.1 resolution, or 4 digits when far beyond any range (1e+20).
std::string readable(double v) {
  if (!std::isfinite(v)) return "over 1.8e+308";  // hypot(1e308, 1e308)
  return std::fabs(v) < 1e9 ? fmt::format("{:.1f}", v) : fmt::format("{:.4g}", v);
}
}  // namespace

std::string aim_unreachable_message(const Scenario& s, const AimTarget& t, const AimResult& r, bool by_speed) {
  const auto len = [&](double m) { return from_si(m, Dim::length, s.units); };
  const std::string_view lu = unit_symbol(Dim::length, s.units);
  if (by_speed) {
    return fmt::format("unreachable: no speed up to {:.1f} {} at {:.1f}° lands on the target (best {:.1f} {})",
                       from_si(r.speed_tried, Dim::speed, s.units), unit_symbol(Dim::speed, s.units),
                       launch_polar(s.problem).angle * kDeg, len(r.max_range), lu);
  }
  if (r.max_range == 0.0) {
    // No range at all: the flights do not finish (a speed so large the state overflows), or
    // the shot has no speed to carry it, whatever the target's height.
    const Summary nominal = solve(s.problem, SolveOptions{}, {});
    if (nominal.status == Status::non_finite || nominal.status == Status::step_underflow) {
      return fmt::format("unreachable: no flight at this speed finishes (the scenario's own flight ends {} at t = {:g} s)",
                         to_string(nominal.status), nominal.final_state.t);
    }
  }
  const double d = t.z ? std::hypot(t.x, *t.z) : std::fabs(t.x);
  if (r.max_range == 0.0 && t.y <= s.problem.launch.position.y()) {  // the apex is the launch point, at least
    return fmt::format("unreachable: the target at {} {} is beyond the maximum range at this speed, 0 {}",
                       readable(len(d)), lu, lu);
  }
  if (r.max_range > 0.0) {
    return fmt::format("unreachable: the target at {} {} is beyond the maximum range at this speed, {:.1f} {} at "
                       "{:.1f}°",
                       readable(len(d)), lu, len(r.max_range), lu, r.max_range_angle * kDeg);
  }
  return fmt::format("unreachable: the target height {} {} is above every apex at this speed", readable(len(t.y)), lu);
}

std::string zero_unreachable_message(const Scenario& s, const ZeroSolution& z, double distance, double miss_tol) {
  if (z.miss <= miss_tol) {  // a zero, but tilted by the look angle past 90 deg
    return fmt::format("unreachable: the zero's {:.4g}° above the line of sight and the look angle give {:.4g}°, "
                       "beyond 90°",
                       z.sight_angle * kDeg, z.angle * kDeg);
  }
  return fmt::format("unreachable: no elevation at {:g} {} crosses the line of sight {} {} downrange",
                     from_si(launch_polar(s.problem).speed, Dim::speed, s.units), unit_symbol(Dim::speed, s.units),
                     readable(from_si(distance, Dim::length, s.units)), unit_symbol(Dim::length, s.units));
}

void append_terminal(std::string& out, double terminal_velocity, UnitSystem u, bool csv) {
  const TerminalRecord r{terminal_velocity, u};
  if (csv) {
    detail::append_csv_names<TerminalRecord>(out, kTerminal, std::nullopt);
    out += '\n';
    detail::append_csv_row<TerminalRecord>(out, kTerminal, r, u);
  } else {
    JsonWriter j(out);
    detail::write_json_object<TerminalRecord>(j, kTerminal, r, u);
    out += '\n';
  }
}

void append_aim_json(std::string& out, const AimAnswer& a) {
  JsonWriter j(out);
  detail::write_json_object<AimAnswer>(j, kAim, a, a.s.units);
  out += '\n';
}

}  // namespace traj::io
