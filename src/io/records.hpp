#pragma once
// The record writers other io writers build on (each record's field table is
// in its own file: summary_record.cpp, ...).
#include <span>

#include "fields.hpp"
#include "traj/io/scenario.hpp"
#include "traj/io/writers.hpp"
#include "traj/result.hpp"

namespace traj::io::detail {

// The summary's fields, into the object `j` has open (summary, run, sweep).
void write_summary_fields(JsonWriter& j, const Scenario& s, const Summary& sum);

// A trajectory row (traj run) as a record: the sample and its scenario.
struct TrajectoryRow {
  const Scenario& s;
  const Sample& row;
};
// The trajectory row's field table: field i is trajectory_columns()[i] (its name, dimension
// and value), then `scenario` (the scenario's name: CSV with several scenarios) at
// kScenarioField and `event` (left out when the row has none) at kEventField.
std::span<const Field<TrajectoryRow>> trajectory_fields();
std::size_t trajectory_scenario_field();
std::size_t trajectory_event_field();

}  // namespace traj::io::detail
