// Self-contained regression cases in tests/regression/<case>/: scenario.json,
// reference.csv (computed independently, see each case's README.md) and
// tolerances.csv. Every row and column must agree within the tolerance; a
// failure prints the worst difference per column.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "traj/io/scenario.hpp"
#include "traj/io/writers.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

Table parse_csv(const std::string& text) {
  Table t;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    if (line.empty()) continue;
    if (t.header.empty()) {
      t.header = split(line);
    } else {
      t.rows.push_back(split(line));
    }
  }
  return t;
}

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

class RegressionCaseTest : public ::testing::TestWithParam<std::string> {};

TEST_P(RegressionCaseTest, MatchesReferenceCsv) {
  const std::string dir = std::string(TRAJ_SOURCE_DIR) + "/tests/regression/" + GetParam() + "/";
  const Table ref = parse_csv(read_text(dir + "reference.csv"));
  const Table tol_table = parse_csv(read_text(dir + "tolerances.csv"));
  ASSERT_FALSE(ref.rows.empty()) << dir << "reference.csv";
  ASSERT_FALSE(tol_table.rows.empty()) << dir << "tolerances.csv";
  std::map<std::string, double> tol;
  std::map<std::string, std::string> unit;
  for (const auto& r : tol_table.rows) {
    ASSERT_EQ(r.size(), 3u) << "tolerances.csv: column,tolerance,unit";
    tol[r[0]] = std::stod(r[1]);
    unit[r[0]] = r[2];
  }

  const auto scenarios = io::load_scenarios(dir + "scenario.json", {});
  ASSERT_EQ(scenarios.size(), 1u);
  const io::Scenario& s = scenarios[0];
  ASSERT_EQ(s.units, io::UnitSystem::si) << "reference columns are SI";
  std::string csv = io::trajectory_csv_header(io::Columns::of(s), false);
  solve(s.problem, SolveOptions{s.interval},
        [&](const Sample& row) { io::append_trajectory_csv_row(csv, s, io::Columns::of(s), row, false); });
  const Table got = parse_csv(csv);

  ASSERT_EQ(got.header, ref.header);
  ASSERT_EQ(got.rows.size(), ref.rows.size()) << "row count";
  for (const auto& [col, t] : tol) {
    bool found = false;
    for (const auto& h : ref.header) found = found || h == col;
    ASSERT_TRUE(found) << "tolerances.csv names unknown column " << col;
  }

  struct Worst {
    double diff = 0.0;
    std::size_t row = 0;
  };
  std::vector<Worst> worst(ref.header.size());
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    ASSERT_EQ(got.rows[i].size(), ref.header.size()) << "row " << i;
    ASSERT_EQ(ref.rows[i].size(), ref.header.size()) << "reference row " << i;
    for (std::size_t c = 0; c < ref.header.size(); ++c) {
      const double d = std::fabs(std::stod(got.rows[i][c]) - std::stod(ref.rows[i][c]));
      if (!(d <= worst[c].diff)) worst[c] = Worst{d, i};
    }
  }
  std::ostringstream report;
  bool ok = true;
  for (std::size_t c = 0; c < ref.header.size(); ++c) {
    const std::string& col = ref.header[c];
    const auto it = tol.find(col);
    if (it == tol.end()) continue;
    const bool pass = worst[c].diff <= it->second;
    ok = ok && pass;
    report << "\n  " << col << ": worst |diff| " << worst[c].diff << " " << unit[col] << " at row " << worst[c].row
           << " (tolerance " << it->second << ")" << (pass ? "" : "  FAIL");
  }
  EXPECT_TRUE(ok) << GetParam() << ":" << report.str();
  EXPECT_EQ(tol.size(), ref.header.size()) << "every column needs a tolerance";
}

// Every folder under tests/regression/ is a case.
std::vector<std::string> all_cases() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::string(TRAJ_SOURCE_DIR) + "/tests/regression")) {
    if (e.is_directory()) names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Cases, RegressionCaseTest, ::testing::ValuesIn(all_cases()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace traj
