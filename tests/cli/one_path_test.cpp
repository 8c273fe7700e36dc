// One path from scenario to answer, through the executable: a sweep point, a
// Monte Carlo draw and aim's answer flown again agree with `summary --set`,
// for the rocket of the one-path issue (shipped model_rocket.json: the
// launch angle gives the rocket's direction, body.mass is the dry airframe).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "run_traj.hpp"

namespace traj::test {
namespace {

constexpr double kRelTol = 1e-12;  // relative: both routes derive the same Problem
constexpr double kMissTol = 1e-6;  // m, aim's default hit tolerance

double number_after(const std::string& text, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  const std::size_t p = text.find(k);
  if (p == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + p + k.size(), nullptr);
}

// `summary --set path=value` on the shipped rocket, as CSV: the header and the row.
std::pair<std::string, std::string> summary_set(const std::string& path, const std::string& value) {
  const RunResult r = run_traj({"summary", source_path("scenarios/model_rocket.json"), "--format", "csv", "--set",
                                path + "=" + value});
  EXPECT_EQ(r.rc, 0) << r.err;
  const auto l = lines(r.out);
  EXPECT_EQ(l.size(), 2u);
  return {l.at(0), l.at(1)};
}

void expect_close(double a, double b, const std::string& what) {
  EXPECT_NEAR(a, b, kRelTol * std::max(std::fabs(a), std::fabs(b))) << what;
}

TEST(OnePathTest, RocketSweepMatchesSetForEveryPath) {
  struct Case {
    std::string path, values;
  };
  const Case cases[] = {{"launch.angle", "60,70,80,90"},
                        {"launch.azimuth", "30"},
                        {"body.mass", "0.05"},
                        {"drag.cd", "0.3,0.8"},
                        {"rocket.rail_length", "0.5,2"}};
  for (const Case& c : cases) {
    const RunResult s = run_traj({"sweep", source_path("scenarios/model_rocket.json"), "--vary", c.path + "=" + c.values});
    ASSERT_EQ(s.rc, 0) << s.err;
    const auto rows = lines(s.out);
    ASSERT_GE(rows.size(), 2u);
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const std::string value = split_csv(rows[i]).at(0);
      const auto [header, row] = summary_set(c.path, value);
      for (const char* col : {"range", "apex_height", "impact_x", "impact_z", "time_of_flight", "burnout_mass"}) {
        expect_close(csv_value(rows[0], rows[i], col), csv_value(header, row, col), c.path + "=" + value + " " + col);
      }
    }
  }
}

TEST(OnePathTest, RocketAngleChangesTheFlight) {
  const auto [h60, r60] = summary_set("launch.angle", "60");
  const auto [h85, r85] = summary_set("launch.angle", "85");
  EXPECT_GT(csv_value(h60, r60, "range"), 2.0 * csv_value(h85, r85, "range"));  // a flatter launch flies further
  const auto [hz, rz] = summary_set("launch.azimuth", "30");
  EXPECT_GT(csv_value(hz, rz, "impact_z"), 1.0);  // m: the azimuth turns the rocket
  // body.mass is the dry airframe: the burnout mass is it plus the motor's casing.
  const auto [hm, rm] = summary_set("body.mass", "0.05");
  EXPECT_GT(csv_value(hm, rm, "burnout_mass"), 0.05);
}

TEST(OnePathTest, MonteCarloAngleSpreadIsReal) {
  const RunResult r = run_traj({"montecarlo", source_path("scenarios/model_rocket.json"), "--samples", "50",
                                "--vary-normal", "launch.angle=80,3"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::size_t range = r.out.find("\"range\":");
  ASSERT_NE(range, std::string::npos);
  EXPECT_GT(number_after(r.out.substr(range), "stddev"), 1.0);  // m: the angle moves the landing
}

TEST(OnePathTest, AimAnswerFlownBySummaryHitsTheTarget) {
  const RunResult a = run_traj({"aim", source_path("scenarios/model_rocket.json"), "--target", "100"});
  ASSERT_EQ(a.rc, 0) << a.err;
  ASSERT_NE(a.out.find("\"status\":\"hit\""), std::string::npos) << a.out;
  char angle[40];
  std::snprintf(angle, sizeof angle, "%.17g", number_after(a.out, "angle_deg"));
  const auto [h, row] = summary_set("launch.angle", angle);
  EXPECT_NEAR(csv_value(h, row, "range"), 100.0, kMissTol * 10);
}

}  // namespace
}  // namespace traj::test
