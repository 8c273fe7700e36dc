#pragma once
// CSV and JSON writers. Numbers leave the core in SI and are converted to
// the scenario's unit system here. Every number printed is finite: a
// non-finite value is written as null (JSON) or an empty field (CSV).
#include <cstdint>
#include <string>
#include <vector>

#include "traj/io/scenario.hpp"
#include "traj/result.hpp"

namespace traj::io {

// Which trajectory columns an output has: a set over the table of
// src/io/include/traj/io/columns.hpp (the one list of columns, in CSV order).
struct Columns {
  std::uint32_t mask = 0;  // bit i: trajectory_columns()[i]
  static Columns of(const Scenario& s);  // the columns available for s
  static Columns all();                  // every column
  void merge(const Columns& o) { mask |= o.mask; }  // the union, for one header over several scenarios
};

// "t,x,y,z,vx,vy,vz,speed[,re,cd][,spin,cl][,mass][,thrust][,scenario]"
std::string trajectory_csv_header(const Columns& c, bool scenario_column);
void append_trajectory_csv_row(std::string& out, const Scenario& s, const Columns& c, const Sample& row,
                               bool scenario_column);

// One line: {"summary": {...}, "trajectory": [{...}, ...]}
void append_run_json(std::string& out, const Scenario& s, const Summary& sum, const std::vector<Sample>& rows);

// One line of JSON (JSON Lines for several).
void append_summary_json(std::string& out, const Scenario& s, const Summary& sum);
// One header, then one row per scenario.
std::string summary_csv_header();
void append_summary_csv(std::string& out, const Scenario& s, const Summary& sum);

// JSON string literal with escapes.
void append_json_string(std::string& out, std::string_view s);

}  // namespace traj::io
