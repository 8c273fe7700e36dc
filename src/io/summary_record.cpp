// The summary: one field table (kSummary) prints both its JSON object and
// its CSV row, so the two hold the same fields. To add a field: one row.
#include <cmath>

#include "fields.hpp"
#include "point_fields.hpp"
#include "records.hpp"
#include "sight_fields.hpp"
#include "traj/io/writers.hpp"

namespace traj::io {

namespace {

using detail::Field;
using detail::FieldValue;
using detail::integer;
using detail::Omitted;
using detail::or_null;
using detail::or_omitted;
using detail::Point;

struct SummaryRecord {
  const Scenario& s;
  const Summary& sum;
};
using SummaryField = Field<SummaryRecord>;

// A group's presence: true, or `absent` (nullptr: null in JSON; Omitted: left out).
FieldValue there(bool present, FieldValue absent) { return present ? FieldValue(true) : absent; }

const EventPoint& apex_of(const SummaryRecord& r) { return *r.sum.apex; }
const EventPoint& impact_of(const SummaryRecord& r) { return *r.sum.impact; }
const EventPoint& final_of(const SummaryRecord& r) { return r.sum.final_state; }
const EventPoint& burnout_of(const SummaryRecord& r) { return *r.sum.rocket->burnout; }
const EventPoint& rail_exit_of(const SummaryRecord& r) { return *r.sum.rocket->rail_exit; }

using Apex = Point<SummaryRecord, apex_of>;
constexpr SummaryField kApex[] = {
    {.name = "time", .dim = Dim::time, .get = Apex::time},
    {.name = "height", .dim = Dim::length, .get = Apex::component<1>},
    {.name = "x", .dim = Dim::length, .get = Apex::component<0>},
    {.name = "z", .dim = Dim::length, .get = Apex::component<2>},
};

constexpr auto kFinal = detail::point_fields<SummaryRecord, final_of>();

// An event of a rocket's flight: {time, speed, altitude, x, mass}.
template <class R, const EventPoint& (*At)(const R&)>
constexpr Field<R> kStageEvent[] = {
    {.name = "time", .dim = Dim::time, .get = Point<R, At>::time},
    {.name = "speed", .dim = Dim::speed, .get = Point<R, At>::speed},
    {.name = "altitude", .dim = Dim::length, .get = Point<R, At>::template component<1>},
    {.name = "x", .dim = Dim::length, .get = Point<R, At>::template component<0>},
    {.name = "mass", .dim = Dim::mass, .get = Point<R, At>::mass},
};

using RailExit = Point<SummaryRecord, rail_exit_of>;
constexpr SummaryField kRailExit[] = {
    {.name = "time", .dim = Dim::time, .get = RailExit::time},
    {.name = "speed", .dim = Dim::speed, .get = RailExit::speed},
};

// A flight event of the events list; a device that never deployed has null figures.
struct EventRecord {
  const FlightEvent& e;
};
const EventPoint& event_point(const EventRecord& r) { return *r.e.point; }
using EventFigure = Point<EventRecord, event_point>;
template <FieldValue (*F)(const EventRecord&)>
FieldValue if_point(const EventRecord& r) {
  return r.e.point ? F(r) : FieldValue(nullptr);
}
constexpr Field<EventRecord> kEvent[] = {
    {.name = "name", .get = [](const EventRecord& r) -> FieldValue { return std::string_view(r.e.name); }},
    {.name = "time", .dim = Dim::time, .get = if_point<EventFigure::time>},
    {.name = "altitude", .dim = Dim::length, .get = if_point<EventFigure::component<1>>},
    {.name = "speed", .dim = Dim::speed, .get = if_point<EventFigure::speed>},
};

// One stage of several: its ignition, burnout and separation (null when the run
// ended first; the last stage has no separation).
struct StageRecord {
  const Problem& p;
  const RocketSummary& r;
  std::size_t i;
};
const EventPoint& ignition_of(const StageRecord& r) { return *r.r.stages[r.i].ignition; }
const EventPoint& stage_burnout_of(const StageRecord& r) { return *r.r.stages[r.i].burnout; }
const EventPoint& separation_of(const StageRecord& r) { return *r.r.stages[r.i].separation; }
constexpr Field<StageRecord> kStage[] = {
    {.name = "stage", .get = [](const StageRecord& r) -> FieldValue { return std::uint64_t{r.i + 1}; }},
    {.name = "motor",
     .get = [](const StageRecord& r) -> FieldValue {
       const std::string& m = r.p.rocket->stages[r.i].motor_name;
       return m.empty() ? FieldValue(Omitted{}) : FieldValue(std::string_view(m));
     }},
    {.name = "ignition",
     .get = [](const StageRecord& r) { return there(r.r.stages[r.i].ignition.has_value(), nullptr); },
     .group = kStageEvent<StageRecord, ignition_of>},
    {.name = "burnout",
     .get = [](const StageRecord& r) { return there(r.r.stages[r.i].burnout.has_value(), nullptr); },
     .group = kStageEvent<StageRecord, stage_burnout_of>},
    {.name = "separation",
     .get = [](const StageRecord& r) {
       if (r.i + 1 == r.r.stages.size()) return FieldValue(Omitted{});
       return there(r.r.stages[r.i].separation.has_value(), nullptr);
     },
     .group = kStageEvent<StageRecord, separation_of>},
};

// A tracked spent stage: its landing {time, x..speed, distance}, null when it did not land.
struct SpentRecord {
  const SpentStage& sp;
};
const EventPoint& landing_of(const SpentRecord& r) { return *r.sp.landing; }
// The horizontal distance of the landing from the rocket's launch point, after the point's rows.
constexpr auto kLanding = detail::point_fields<SpentRecord, landing_of, 1>({Field<SpentRecord>{
    .name = "distance",
    .dim = Dim::length,
    .get = [](const SpentRecord& r) -> FieldValue { return r.sp.distance.value_or(NAN); }}});
constexpr Field<SpentRecord> kSpent[] = {
    {.name = "stage", .get = [](const SpentRecord& r) -> FieldValue { return std::uint64_t{r.sp.stage}; }},
    {.name = "mass", .dim = Dim::mass, .get = [](const SpentRecord& r) -> FieldValue { return r.sp.mass; }},
    {.name = "status", .get = [](const SpentRecord& r) -> FieldValue { return to_string(r.sp.status); }},
    {.name = "landing",
     .get = [](const SpentRecord& r) { return there(r.sp.landing.has_value(), nullptr); },
     .group = kLanding},
};

// The hit on the shooter's target plane: where (its range along the line of
// sight, its position), and its figures against the line of sight (sight_fields.hpp).
const SightPoint& target_of(const SummaryRecord& r) { return *r.sum.target; }
UnitSystem units_of(const SummaryRecord& r) { return r.s.units; }
bool mass_of(const SummaryRecord& r) { return r.s.has_mass; }
constexpr auto kTargetSight = detail::sight_fields<SummaryRecord, target_of, units_of, mass_of>();
constexpr SummaryField kTarget[] = {
    {.name = "time", .dim = Dim::time, .get = [](const SummaryRecord& r) -> FieldValue { return target_of(r).t; }},
    {.name = "distance", .dim = Dim::length, .get = [](const SummaryRecord& r) -> FieldValue { return target_of(r).distance; }},
    {.name = "x", .dim = Dim::length, .get = [](const SummaryRecord& r) -> FieldValue { return target_of(r).x[kPosX]; }},
    {.name = "y", .dim = Dim::length, .get = [](const SummaryRecord& r) -> FieldValue { return target_of(r).x[kPosY]; }},
    {.name = "z", .dim = Dim::length, .get = [](const SummaryRecord& r) -> FieldValue { return target_of(r).x[kPosZ]; }},
    {.name = "speed", .dim = Dim::speed, .get = [](const SummaryRecord& r) -> FieldValue { return target_of(r).speed; }},
    kTargetSight[0], kTargetSight[1], kTargetSight[2], kTargetSight[3], kTargetSight[4],
    kTargetSight[5], kTargetSight[6], kTargetSight[7], kTargetSight[8],
};

bool has_rocket(const SummaryRecord& r) { return r.sum.rocket.has_value(); }
bool several_stages(const SummaryRecord& r) { return has_rocket(r) && r.sum.rocket->stages.size() > 1; }

constexpr SummaryField kSummary[] = {
    {.name = "name", .get = [](const SummaryRecord& r) -> FieldValue { return std::string_view(r.s.name); }},
    {.name = "status", .get = [](const SummaryRecord& r) -> FieldValue { return to_string(r.sum.status); }},
    {.name = "solver", .get = [](const SummaryRecord& r) -> FieldValue { return to_string(r.sum.solver); }},
    {.name = "units", .get = [](const SummaryRecord& r) -> FieldValue { return to_string(r.s.units); }},
    {.name = "case", .get = [](const SummaryRecord& r) -> FieldValue { return to_string(r.s.launch_case); }},
    // Without an impact: time_of_flight, range and impact are null; without an apex, apex is.
    {.name = "time_of_flight", .dim = Dim::time, .get = [](const SummaryRecord& r) { return or_null(r.sum.time_of_flight); }},
    {.name = "range", .dim = Dim::length, .get = [](const SummaryRecord& r) { return or_null(r.sum.range); }},
    {.name = "apex", .get = [](const SummaryRecord& r) { return there(r.sum.apex.has_value(), nullptr); }, .group = kApex},
    {.name = "impact",
     .get = [](const SummaryRecord& r) { return there(r.sum.impact.has_value(), nullptr); },
     .group = detail::kImpactFields<SummaryRecord, impact_of>},
    // The shooter's target plane (target.distance): left out without one, null when not reached.
    {.name = "target",
     .get = [](const SummaryRecord& r) -> FieldValue {
       if (!r.s.problem.target.distance) return Omitted{};
       return there(r.sum.target.has_value(), nullptr);
     },
     .group = kTarget},
    // The state where the run ended, always there.
    {.name = "final", .get = [](const SummaryRecord&) -> FieldValue { return true; }, .group = kFinal},
    {.name = "max_speed", .dim = Dim::speed, .get = [](const SummaryRecord& r) -> FieldValue { return r.sum.max_speed; }},
    {.name = "max_acceleration",
     .dim = Dim::acceleration,
     .get = [](const SummaryRecord& r) -> FieldValue {
       if (r.sum.solver != SolverKind::numeric) return Omitted{};
       return r.sum.max_acceleration;
     }},
    {.name = "steps", .get = [](const SummaryRecord& r) { return integer(r.sum.steps); }},
    {.name = "rhs_evals", .get = [](const SummaryRecord& r) { return integer(r.sum.rhs_evals); }},
    {.name = "rejected_steps", .get = [](const SummaryRecord& r) { return integer(r.sum.rejected_steps); }},
    {.name = "terminal_velocity",
     .dim = Dim::speed,
     .get = [](const SummaryRecord& r) { return or_omitted(r.sum.terminal_velocity); }},
    {.name = "max_mach", .get = [](const SummaryRecord& r) { return or_omitted(r.sum.max_mach); }},
    // body.twist (and drag).
    {.name = "stability_factor", .get = [](const SummaryRecord& r) { return or_omitted(r.sum.stability_factor); }},
    // In the unit of the range table's spin_drift (in or cm), as the target's.
    {.name = "spin_drift",
     .get = [](const SummaryRecord& r) -> FieldValue {
       if (!r.sum.spin_drift) return Omitted{};
       return detail::in_small(*r.sum.spin_drift, r.s.units);
     },
     .unit_in = detail::small_length},
    // Spin: the lift model, S at launch, and which model's C_D is in use when it replaces drag.cd.
    {.name = "spin_model",
     .get = [](const SummaryRecord& r) -> FieldValue {
       if (!r.s.problem.spin) return Omitted{};
       return lift_model_name(r.s.problem.spin->model);
     }},
    {.name = "spin_factor",
     .get = [](const SummaryRecord& r) -> FieldValue {
       if (!r.s.problem.spin) return Omitted{};
       return or_null(r.sum.launch_spin_factor);
     }},
    {.name = "cd_model",
     .get = [](const SummaryRecord& r) -> FieldValue {
       if (!r.s.problem.spin || !r.sum.cd_model) return Omitted{};
       return *r.sum.cd_model;
     }},
    // A rocket: left out without one, or when the run ended before the event.
    {.name = "liftoff_time",
     .dim = Dim::time,
     .get = [](const SummaryRecord& r) -> FieldValue {
       if (!has_rocket(r)) return Omitted{};
       return or_omitted(r.sum.rocket->liftoff_time);
     }},
    {.name = "burnout",  // the last stage's
     .get = [](const SummaryRecord& r) { return there(has_rocket(r) && r.sum.rocket->burnout, Omitted{}); },
     .group = kStageEvent<SummaryRecord, burnout_of>},
    {.name = "rail_exit",
     .get = [](const SummaryRecord& r) { return there(has_rocket(r) && r.sum.rocket->rail_exit, Omitted{}); },
     .group = kRailExit},
    {.name = "total_impulse",  // of every stage
     .dim = Dim::impulse,
     .get = [](const SummaryRecord& r) -> FieldValue {
       if (!has_rocket(r)) return Omitted{};
       return r.sum.rocket->total_impulse;
     }},
    {.name = "propellant_mass",
     .dim = Dim::mass,
     .get = [](const SummaryRecord& r) -> FieldValue {
       if (!has_rocket(r)) return Omitted{};
       return r.sum.rocket->propellant_mass;
     }},
    // Several stages: each one's events, and each tracked spent stage's landing.
    {.name = "stages",
     .get = [](const SummaryRecord& r) -> FieldValue {
       if (!several_stages(r)) return Omitted{};
       return true;
     },
     .list =
         [](JsonWriter& j, const SummaryRecord& r) {
           j.begin_array();
           for (std::size_t i = 0; i < r.sum.rocket->stages.size(); ++i) {
             detail::write_json_object<StageRecord>(j, kStage, StageRecord{r.s.problem, *r.sum.rocket, i}, r.s.units);
           }
           j.end_array();
         }},
    {.name = "spent_stages",
     .get = [](const SummaryRecord& r) -> FieldValue {
       if (!several_stages(r) || !r.s.problem.rocket->track_spent_stages) return Omitted{};
       return true;
     },
     .list =
         [](JsonWriter& j, const SummaryRecord& r) {
           j.begin_array();
           for (const SpentStage& sp : r.sum.rocket->spent_stages) {
             detail::write_json_object<SpentRecord>(j, kSpent, SpentRecord{sp}, r.s.units);
           }
           j.end_array();
         }},
    // The flight's events in time order.
    {.name = "events",
     .list =
         [](JsonWriter& j, const SummaryRecord& r) {
           j.begin_array();
           for (const FlightEvent& e : r.sum.events) detail::write_json_object<EventRecord>(j, kEvent, EventRecord{e}, r.s.units);
           j.end_array();
         }},
};

}  // namespace

void detail::write_summary_fields(JsonWriter& j, const Scenario& s, const Summary& sum) {
  detail::write_json_fields<SummaryRecord>(j, kSummary, SummaryRecord{s, sum}, s.units);
}

std::string summary_csv_header(std::optional<UnitSystem> units) {
  std::string h;
  detail::append_csv_names<SummaryRecord>(h, kSummary, units);
  return h + '\n';
}

void append_summary_csv(std::string& out, const Scenario& s, const Summary& sum) {
  detail::append_csv_row<SummaryRecord>(out, kSummary, SummaryRecord{s, sum}, s.units);
}

}  // namespace traj::io
