// Every output record that has both a CSV and a JSON form prints both from
// one field table (src/io/fields.hpp): the JSON object's fields, its groups
// flattened as the CSV names them ("impact" "x": "impact_x"), are the CSV
// header's columns in the same order; a field the JSON leaves out (it does
// not apply to the record) is an empty CSV field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "traj/io/answers.hpp"
#include "traj/io/range_table.hpp"
#include "traj/io/samples.hpp"
#include "traj/io/scenario.hpp"
#include "traj/io/writers.hpp"
#include "traj/range_table.hpp"
#include "traj/solve.hpp"

namespace traj::io {
namespace {

using ordered = nlohmann::ordered_json;

std::vector<std::string> split(std::string line, char sep = ',') {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t c = line.find(sep, start);
    out.push_back(line.substr(start, c == std::string::npos ? c : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

bool has_group(const std::vector<std::string>& header, const std::string& name) {
  return std::any_of(header.begin(), header.end(), [&](const std::string& h) { return h.rfind(name + "_", 0) == 0; });
}

// The JSON object's field names as CSV names: groups flattened, lists (arrays) left out
// (JSON only), and a group that is null (no apex) left out: its CSV fields are empty.
void flatten(const ordered& j, const std::string& prefix, const std::vector<std::string>& header,
             std::vector<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name = prefix + it.key();
    if (it->is_object()) {
      flatten(*it, name + "_", header, out);
    } else if (it->is_array()) {
      continue;
    } else if (it->is_null() && has_group(header, name) &&
               std::find(header.begin(), header.end(), name) == header.end()) {
      continue;
    } else {
      out.push_back(name);
    }
  }
}

// `json` (one record) and the CSV header and row of the same record hold the same fields in
// the same order; what the JSON leaves out is empty in the row.
void expect_same_fields(const ordered& json, const std::string& header_line, const std::string& row_line,
                        const std::string& what) {
  const std::vector<std::string> header = split(header_line), row = split(row_line);
  ASSERT_EQ(row.size(), header.size()) << what << ": " << row_line;
  std::vector<std::string> names;
  flatten(json, "", header, names);
  std::size_t at = 0;
  for (const std::string& n : names) {
    const auto it = std::find(header.begin() + static_cast<long>(at), header.end(), n);
    ASSERT_NE(it, header.end()) << what << ": JSON field " << n << " is not in the CSV header after column " << at
                                << ": " << header_line;
    for (auto k = header.begin() + static_cast<long>(at); k != it; ++k) {
      EXPECT_EQ(row[static_cast<std::size_t>(k - header.begin())], "")
          << what << ": CSV column " << *k << " is filled but the JSON has no such field";
    }
    at = static_cast<std::size_t>(it - header.begin()) + 1;
  }
  for (std::size_t k = at; k < header.size(); ++k) {
    EXPECT_EQ(row[k], "") << what << ": CSV column " << header[k] << " is filled but the JSON has no such field";
  }
}

Scenario shipped(const std::string& file) {
  auto s = load_scenarios(std::string(TRAJ_SOURCE_DIR) + "/scenarios/" + file, {});
  return s.at(0);
}

// Scenarios between them with every group of the summary: apex, impact, final, burnout,
// rail exit, spin, twist, no impact at all.
const char* const kScenarios[] = {"same_level_si.json",    "golf_slice.json",       "model_rocket.json",
                                  "two_stage_rocket.json", "rifle_308_spin_drift.json", "dual_deploy_m1670.json",
                                  "table6_5_skydiver_free_fall.json", "dropped_english.json"};

TEST(FieldTableTest, SummaryCsvAndJsonHoldTheSameFields) {
  const std::string header = summary_csv_header();
  for (const char* f : kScenarios) {
    const Scenario s = shipped(f);
    const Summary sum = solve(s.problem, SolveOptions{}, nullptr);
    std::string json, row;
    append_summary_json(json, s, sum);
    append_summary_csv(row, s, sum);
    expect_same_fields(ordered::parse(json), header, row, f);
  }
}

TEST(FieldTableTest, TrajectoryRowCsvAndJsonHoldTheSameFields) {
  for (const char* f : kScenarios) {
    const Scenario s = shipped(f);
    std::vector<Sample> rows;
    const Summary sum = solve(s.problem, SolveOptions{default_interval(s)}, [&](const Sample& r) { rows.push_back(r); });
    ASSERT_GE(rows.size(), 2u) << f;
    const Columns c = Columns::of(s);
    std::string json;
    append_run_json(json, s, sum, rows, &c);
    const ordered j = ordered::parse(json);
    const std::string header = trajectory_csv_header(c, false);
    for (std::size_t i : {std::size_t{0}, rows.size() - 1}) {
      std::string row;
      append_trajectory_csv_row(row, s, c, rows[i], false);
      expect_same_fields(j["trajectory"][i], header, row, std::string(f) + " row " + std::to_string(i));
    }
  }
}

TEST(FieldTableTest, RangeTableRowCsvAndJsonHoldTheSameFields) {
  for (const char* f : {"rifle_308_g1.json", "rifle_308_spin_drift.json"}) {
    const Scenario s = shipped(f);
    const TableDistance every = parse_table_distance("100 yd", s, "--every");
    const TableColumns c = range_table_columns(s);
    std::vector<RangeRow> rows;
    RangeTableOptions o;
    o.every = every.si;
    o.to = 5 * every.si;
    const Summary sum = range_table(s.problem, o, [&](const RangeRow& r) { rows.push_back(r); });
    ASSERT_FALSE(rows.empty()) << f;
    std::string json, row;
    append_range_table_json(json, s, c, every, sum, rows);
    append_range_table_csv_row(row, s, c, every, rows[0]);
    const ordered j = ordered::parse(json);
    const std::string header = range_table_csv_header(s, c, every);
    expect_same_fields(j["table"][0], header, row, f);
    // The "columns" object names the same fields, each with its unit, as the CSV header with units.
    std::vector<std::string> units_header = split(range_table_csv_header(s, c, every, true));
    std::size_t k = 0;
    for (auto it = j["columns"].begin(); it != j["columns"].end(); ++it, ++k) {
      ASSERT_LT(k, units_header.size()) << f;
      const std::string unit = it->get<std::string>();
      EXPECT_EQ(units_header[k], unit.empty() ? it.key() : it.key() + "[" + unit + "]") << f;
    }
    EXPECT_EQ(k, units_header.size()) << f;
  }
}

TEST(FieldTableTest, SampleCsvAndJsonHoldTheSameFields) {
  const Scenario s = shipped("golf_slice.json");
  const Summary sum = solve(s.problem, SolveOptions{}, nullptr);
  const std::vector<std::string> paths{"launch.speed", "wind.2"};
  SampleRecord ok;
  ok.sample = 7;
  ok.units = s.units;
  ok.values = {70.25, -1.5};
  set_sample_result(ok, s, sum);
  SampleRecord bad;
  bad.sample = 8;
  bad.units = s.units;
  bad.values = {-3.0, 0.5};
  bad.error = "sample 8: launch.speed: must be > 0";
  RunIdentity id;
  id.name = s.name;
  id.digest = "0123456789abcdef";
  id.seed = 3;
  id.vary = "launch.speed~normal(70 1.5);wind.2~uniform(-3 3)";
  id.samples = 100;
  id.shard_k = 1;
  id.shard_m = 4;
  const std::string header = sample_csv_header(paths);
  for (const SampleRecord* r : {&ok, &bad}) {
    std::string json, row;
    append_sample_json(json, *r, paths, id);
    append_sample_csv(row, *r, paths, id);
    expect_same_fields(ordered::parse(json), header, row, r->status ? "a solved sample" : "an invalid draw");
  }
}

TEST(FieldTableTest, TerminalCsvAndJsonHoldTheSameFields) {
  for (const UnitSystem u : {UnitSystem::si, UnitSystem::english}) {
    std::string json, csv;
    append_terminal(json, 42.5, u, false);
    append_terminal(csv, 42.5, u, true);
    const std::vector<std::string> lines = split(csv, '\n');
    ASSERT_EQ(lines.size(), 2u) << csv;  // the header and one row
    expect_same_fields(ordered::parse(json), lines[0], lines[1], std::string(to_string(u)));
  }
}

}  // namespace
}  // namespace traj::io
