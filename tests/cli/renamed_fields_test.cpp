// The output fields renamed in README "Changelog": each meaning of "drift" has
// its own name, the summary's copy of range is gone, and --merge still reads
// per-sample files written before the rename.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_traj.hpp"

namespace traj::test {
namespace {

using nlohmann::json;

constexpr double kLengthTol = 1e-9;  // m: the same number printed twice, shortest round trip

TEST(RenamedFieldsTest, SummaryImpactHasNoCopyOfRange) {
  const RunResult r = run_traj({"summary", source_path("scenarios/golf_slice.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j["impact"].is_object()) << r.out;
  EXPECT_FALSE(j["impact"].contains("drift")) << r.out;
  EXPECT_FALSE(j["impact"].contains("range")) << r.out;
  // range is the horizontal distance of the impact from the launch point (launched at the origin).
  const double x = j["impact"]["x"].get<double>(), z = j["impact"]["z"].get<double>();
  EXPECT_NEAR(j["range"].get<double>(), std::hypot(x, z), kLengthTol);
  EXPECT_EQ(j["solver"], "numeric");
  const RunResult v = run_traj({"summary", source_path("scenarios/same_level_si.json")});
  ASSERT_EQ(v.rc, 0) << v.err;
  EXPECT_EQ(json::parse(v.out)["solver"], "analytic");
}

TEST(RenamedFieldsTest, SummaryCsvHasTheJsonOnlyFieldsToo) {
  const RunResult r = run_traj({"summary", source_path("scenarios/model_rocket.json"), "--format", "csv"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 2u) << r.out;
  const RunResult j = run_traj({"summary", source_path("scenarios/model_rocket.json")});
  ASSERT_EQ(j.rc, 0) << j.err;
  const json s = json::parse(j.out);
  ASSERT_TRUE(s.contains("burnout") && s.contains("propellant_mass")) << j.out;
  EXPECT_EQ(csv_value(ls[0], ls[1], "burnout_x"), s["burnout"]["x"].get<double>());
  EXPECT_EQ(csv_value(ls[0], ls[1], "propellant_mass"), s["propellant_mass"].get<double>());
  if (s.contains("rail_exit")) {
    EXPECT_EQ(csv_value(ls[0], ls[1], "rail_exit_speed"), s["rail_exit"]["speed"].get<double>());
  }
  EXPECT_EQ(ls[0].find(",drift"), std::string::npos) << ls[0];
}

TEST(RenamedFieldsTest, MonteCarloLateralIsTheImpactOffsetZ) {
  const std::string path = (std::filesystem::temp_directory_path() / "traj_renamed_lateral.jsonl").string();
  const RunResult r = run_traj({"montecarlo", "--set", "launch.speed=50", "--set", "launch.angle=40", "--set",
                                "wind=[0,0,0]", "--set", "drag.cd=0.3", "--set", "body.mass=0.1", "--set", "body.diameter=0.04", "--samples",
                                "20", "--seed", "3", "--vary-uniform", "wind.2=-3,3", "--samples-out", path});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json stats = json::parse(r.out);
  EXPECT_FALSE(stats.contains("drift")) << r.out;
  ASSERT_TRUE(stats.contains("lateral")) << r.out;
  EXPECT_EQ(stats["lateral"]["count"], 20);
  std::ifstream in(path);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    const json s = json::parse(line);
    EXPECT_FALSE(s.contains("drift")) << line;
    EXPECT_EQ(s["lateral"].get<double>(), s["impact_z"].get<double>()) << line;  // launched at the origin
    ++n;
  }
  EXPECT_EQ(n, 20u);
  std::filesystem::remove(path);
}

TEST(RenamedFieldsTest, MergeReadsTheDriftOfOlderFiles) {
  const std::string path = (std::filesystem::temp_directory_path() / "traj_renamed_old.jsonl").string();
  {
    std::ofstream out(path);
    out << R"({"sample":0,"units":"si","launch.speed":50,"status":"impact","range":200,"drift":-1.5,"apex":60,)"
        << R"("time_of_flight":6,"impact_speed":40,"impact_x":200,"impact_z":-1.5})" << '\n';
    out << R"({"sample":1,"units":"si","launch.speed":51,"status":"impact","range":210,"drift":2.5,"apex":62,)"
        << R"("time_of_flight":6.1,"impact_speed":41,"impact_x":210,"impact_z":2.5})" << '\n';
  }
  const RunResult r = run_traj({"montecarlo", "--merge", path});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json stats = json::parse(r.out);
  EXPECT_EQ(stats["lateral"]["count"], 2);
  EXPECT_EQ(stats["lateral"]["min"].get<double>(), -1.5);
  EXPECT_EQ(stats["lateral"]["max"].get<double>(), 2.5);
  std::filesystem::remove(path);
}

TEST(RenamedFieldsTest, MergeNamesAnUnknownStatus) {
  const std::string path = (std::filesystem::temp_directory_path() / "traj_renamed_status.jsonl").string();
  {
    std::ofstream out(path);
    out << R"({"sample":0,"units":"si","status":"landed","range":200,"lateral":0,"apex":60,)"
        << R"("time_of_flight":6,"impact_speed":40,"impact_x":200,"impact_z":0})" << '\n';
  }
  const RunResult r = run_traj({"montecarlo", "--merge", path});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find(":1: status: unknown \"landed\""), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace traj::test
