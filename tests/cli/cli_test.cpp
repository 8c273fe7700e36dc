// traj as a user runs it: files, --set one-liners, stdin, formats, errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_traj.hpp"

namespace traj::test {
namespace {

TEST(CliTest, SetOneLinerPrintsSummary) {
  const RunResult r = run_traj({"summary", "--set", "launch.speed=50", "--set", "launch.angle=45"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\"range\":255.1020408163"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"status\":\"impact\""), std::string::npos);
  EXPECT_NE(r.out.find("\"solver\":\"analytic\""), std::string::npos);
  EXPECT_TRUE(r.err.empty());
}

TEST(CliTest, RunCsvHeaderAndRowCount) {
  // T = 7.2154 s; interval 0.5 -> rows at 0, 0.5, ..., 7.0 (15) plus the impact row.
  const RunResult r = run_traj({"run", "--interval", "0.5", "--set", "launch.speed=50", "--set", "launch.angle=45"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_FALSE(ls.empty());
  EXPECT_EQ(ls[0].rfind("t,x,y,z,vx,vy,vz,speed", 0), 0u);
  EXPECT_EQ(ls.size(), 1u + 15u + 1u);
  EXPECT_EQ(ls[1].rfind("0,0,0,0,", 0), 0u);
  EXPECT_EQ(ls.back().rfind("7.215375318230", 0), 0u) << ls.back();
}

TEST(CliTest, StdinScenario) {
  const RunResult r = run_traj({"summary", "-"}, R"({"units":"english","launch":{"speed":190,"angle":30}})");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\"range\":970.91667939"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"units\":\"english\""), std::string::npos);
}

TEST(CliTest, ArrayFileIsABatchInJsonLines) {
  const RunResult r = run_traj({"summary", "-"}, R"([{"launch":{"speed":10,"angle":45}},{"launch":{"speed":20,"angle":45}}])");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(lines(r.out).size(), 2u);
}

TEST(CliTest, SummaryCsvOneRowPerScenario) {
  const RunResult r = run_traj({"summary", "--format", "csv", source_path("scenarios/same_level_si.json"),
                                source_path("scenarios/dropped_english.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 3u);
  EXPECT_EQ(ls[0].rfind("name,status,solver,units,case,time_of_flight,range", 0), 0u);
}

TEST(CliTest, JsonRunHasSummaryAndTrajectory) {
  const RunResult r = run_traj({"run", "--format", "json", source_path("scenarios/target_lower_si.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"summary\":{", 0), 0u);
  EXPECT_NE(r.out.find("\"trajectory\":[{\"t\":0,"), std::string::npos);
}

TEST(CliTest, JsonOutputParses) {
  const RunResult r = run_traj({"run", "--format", "json", "--interval", "1", source_path("scenarios/same_level_si.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("summary").at("status"), "impact");
  EXPECT_NEAR(j.at("summary").at("range").get<double>(), 255.10204081632653, 1e-9);
  ASSERT_EQ(j.at("trajectory").size(), 9u);  // t = 0..7 and the impact row
  EXPECT_NEAR(j.at("trajectory").back().at("t").get<double>(), 7.2153753182300754, 1e-12);
  const RunResult s = run_traj({"summary", source_path("scenarios/same_level_si.json"), source_path("scenarios/dropped_si.json")});
  ASSERT_EQ(s.rc, 0) << s.err;
  for (const auto& line : lines(s.out)) {
    const auto sj = nlohmann::json::parse(line);
    for (const char* k : {"name", "status", "solver", "units", "time_of_flight", "range", "apex", "impact", "max_speed"})
      EXPECT_TRUE(sj.contains(k)) << k;
    for (const char* k : {"time", "x", "y", "z", "vx", "vy", "vz", "speed", "angle_deg"})
      EXPECT_TRUE(sj.at("impact").contains(k)) << k;
  }
}

TEST(CliTest, OutputFileWrittenAtomically) {
  const std::string path = std::filesystem::temp_directory_path() / "traj_cli_out.csv";
  std::filesystem::remove(path);
  RunResult r = run_traj({"run", "-o", path, "--set", "launch.speed=10", "--set", "launch.angle=60"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_TRUE(std::filesystem::exists(path));
  // A failing run leaves the existing file untouched and writes nothing.
  const auto before = std::filesystem::file_size(path);
  r = run_traj({"run", "-o", path, "--set", "launch.speed=-1"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(std::filesystem::file_size(path), before);
  std::filesystem::remove(path);
}

TEST(CliTest, WriteErrorIsExit3) {
  const RunResult r = run_traj({"run", "-o", "/nonexistent-dir/x.csv", "--set", "launch.speed=10"});
  EXPECT_EQ(r.rc, 3);
  EXPECT_NE(r.err.find("/nonexistent-dir/x.csv"), std::string::npos) << r.err;
}

// The book's four cases, as shipped, print the values of Tables 6-1..6-4.
TEST(CliTest, ShippedScenariosGiveTableValues) {
  struct Expect {
    const char* file;
    const char* field;
  };
  const Expect cases[] = {{"scenarios/same_level_si.json", "\"time_of_flight\":7.2153753182"},
                          {"scenarios/target_higher_si.json", "\"time_of_flight\":7.3127129581"},
                          {"scenarios/target_lower_si.json", "\"time_of_flight\":5.0727663178"},
                          {"scenarios/dropped_english.json", "\"range\":980.80965413"},
                          {"scenarios/same_level_english.json", "\"range\":970.91667939"}};
  for (const Expect& e : cases) {
    const RunResult r = run_traj({"summary", source_path(e.file)});
    ASSERT_EQ(r.rc, 0) << e.file << ": " << r.err;
    EXPECT_NE(r.out.find(e.field), std::string::npos) << e.file << ": " << r.out;
  }
}

struct BadInput {
  const char* name;
  std::vector<std::string> args;
  std::string stdin_text;
  int rc;
  const char* message;
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, OneLineErrorAndNoOutput) {
  const BadInput& b = GetParam();
  const RunResult r = run_traj(b.args, b.stdin_text);
  EXPECT_EQ(r.rc, b.rc) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.find("nan"), std::string::npos);
}

const BadInput kBadInputs[] = {
    {"MalformedJson", {"run", "-"}, "{\"launch\": {\"speed\": 10,}\n}", 2, "-:1:"},
    {"MalformedJsonLine2", {"run", "-"}, "{\n  \"launch\": {\"speed\": 10 \"angle\": 3}}", 2, "-:2:"},
    {"WrongType", {"run", "-"}, R"({"launch":{"speed":[1]}})", 2, "launch.speed: expected a number"},
    {"MissingLaunch", {"run", "-"}, R"({"name":"x"})", 2, "launch: required"},
    {"MissingSpeed", {"run", "-"}, R"({"launch":{"angle":10}})", 2, "launch.speed: required"},
    {"NegativeSpeed", {"run", "--set", "launch.speed=-3"}, "", 2, "launch.speed: must be >= 0, got -3 m/s"},
    {"ZeroGravity", {"run", "--set", "launch.speed=3", "--set", "gravity=0"}, "", 2, "gravity: must be > 0"},
    {"AngleTooBig", {"run", "--set", "launch.speed=3", "--set", "launch.angle=95"}, "", 2,
     "launch.angle: must be between -90 and 90 deg"},
    {"UnknownKey", {"run", "--set", "launch.speed=3", "--set", "launch.angel=3"}, "", 2,
     "launch.angel: unknown key (did you mean \"angle\"?)"},
    {"UnknownTopKey", {"run", "-"}, R"({"lanch":{"speed":3}})", 2, "lanch: unknown key (did you mean \"launch\"?)"},
    {"UnknownUnit", {"run", "--set", "launch.speed=3 furlongs"}, "", 2, "launch.speed: unknown unit \"furlongs\""},
    {"WrongDimensionUnit", {"run", "--set", "launch.speed=3 kg"}, "", 2,
     "launch.speed: unit \"kg\" is a mass, expected a speed"},
    {"CaseContradicts", {"run", "--set", "launch.speed=10", "--set", "case=target_higher"}, "", 2,
     "case: \"target_higher\" contradicts"},
    {"BadUnitsName", {"run", "--set", "launch.speed=10", "--set", "units=imperial"}, "", 2,
     "units: expected \"si\" or \"english\""},
    {"EmptyFile", {"run", "-"}, "", 2, "malformed JSON"},
    {"MissingFile", {"run", "/no/such/scenario.json"}, "", 3, "/no/such/scenario.json: cannot open"},
    {"NoScenario", {"summary"}, "", 2, "no scenario"},
    {"BadSetSyntax", {"summary", "--set", "launch.speed"}, "", 2, "expected key.path=value"},
    {"HugeNumber", {"run", "-"}, R"({"launch":{"speed":1e400}})", 2, "-: malformed JSON: number overflow"},
    {"NanLiteral", {"run", "-"}, R"({"launch":{"speed":NaN}})", 2, "malformed JSON"},
    {"UnknownMethod", {"run", "-"}, R"({"launch":{"speed":3},"solver":{"method":"dop54"}})", 2,
     "solver.method: expected \"dopri5\", \"dop853\", \"rk4\" or \"euler\", got \"dop54\""},
};

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTest, ::testing::ValuesIn(kBadInputs),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace traj::test
