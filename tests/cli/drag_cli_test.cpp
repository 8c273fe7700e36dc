// Drag, atmosphere and terminal velocity through the CLI: Table 6-5 with
// `traj terminal`, the shipped scenarios, and every class of bad drag input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "run_traj.hpp"

namespace traj::test {
namespace {

// `traj terminal` reproduces Table 6-5 to the printed mph.
TEST(TerminalCliTest, Table65InEnglishUnits) {
  struct Row {
    const char *weight, *area;
    double mph;
  };
  const Row rows[] = {{"180", "9", 125}, {"180", "226", 25}, {"0.32", "0.045", 75}, {"0.10", "0.015", 72},
                      {"7.5e-5", "1.39e-4", 20}};
  constexpr double kPrintedMph = 0.6;  // the table prints whole mph (its raindrop truncates 20.6)
  for (const Row& r : rows) {
    const RunResult res = run_traj({"terminal", "--units", "english", "--weight", r.weight, "--area", r.area, "--cd", "0.5"});
    ASSERT_EQ(res.rc, 0) << res.err;
    EXPECT_NEAR(field(res.out, "mph"), r.mph, kPrintedMph) << res.out;
    EXPECT_NE(res.out.find("\"unit\":\"ft/s\""), std::string::npos);
  }
}

TEST(TerminalCliTest, LinearDragAndErrors) {
  RunResult r = run_traj({"terminal", "--units", "english", "--mass", "100", "--linear", "30", "--gravity", "32.174"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NEAR(field(r.out, "terminal_velocity"), 107.24666666666667, 1e-9);
  r = run_traj({"terminal", "--mass", "-1", "--area", "0.01", "--cd", "0.5"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--mass: must be > 0"), std::string::npos) << r.err;
  r = run_traj({"terminal", "--mass", "1", "--cd", "0.5"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--cd needs --area or --diameter"), std::string::npos) << r.err;
}

// The Table 6-5 scenarios fall to their terminal speed before impact.
TEST(DragCliTest, Table65ScenariosReachTerminalVelocity) {
  for (const char* name : {"skydiver_free_fall", "skydiver_parachute", "baseball_fall", "golf_ball_fall", "raindrop_fall"}) {
    const RunResult r = run_traj({"summary", source_path(std::string("scenarios/table6_5_") + name + ".json")});
    ASSERT_EQ(r.rc, 0) << name << r.err;
    const double vt = field(r.out, "terminal_velocity");
    const auto impact = r.out.find("\"impact\":");
    const double speed = field(r.out.substr(impact), "speed");
    EXPECT_NEAR(speed, vt, 1e-6 * vt) << name;
    EXPECT_NE(r.out.find("\"solver\":\"numeric\""), std::string::npos);
  }
}

TEST(DragCliTest, TrajectoryHasReynoldsAndCdColumns) {
  const RunResult r = run_traj({"run", source_path("scenarios/smooth_sphere_drag_crisis.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  EXPECT_EQ(ls[0].rfind("t,x,y,z,vx,vy,vz,speed,re,cd", 0), 0u) << ls[0];
}

TEST(DragCliTest, CannonTerminalVelocityFigure611) {
  const RunResult r = run_traj({"summary", source_path("scenarios/cannon2_terminal_velocity.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NEAR(field(r.out, "terminal_velocity"), 107.25, 0.005);
}

TEST(DragCliTest, NumericAndAnalyticAgreeThroughCli) {
  for (const char* f : {"scenarios/same_level_si.json", "scenarios/target_higher_english.json",
                        "scenarios/target_lower_si.json", "scenarios/dropped_english.json"}) {
    const RunResult a = run_traj({"summary", source_path(f)});
    const RunResult n = run_traj({"summary", source_path(f), "--solver", "numeric"});
    ASSERT_EQ(n.rc, 0) << n.err;
    const double ra = field(a.out, "range"), rn = field(n.out, "range");
    EXPECT_NEAR(rn, ra, 1e-9 * ra) << f;
    EXPECT_NE(n.out.find("\"solver\":\"numeric\""), std::string::npos);
  }
}

class TableFile {
 public:
  // Named after the test and process: ctest -j runs each test in its own process.
  TableFile(const std::string& name, const std::string& text) {
    path_ = (std::filesystem::temp_directory_path() /
             ("traj_cd_" + name + "_" + std::to_string(::getpid()) + ".csv")).string();
    std::ofstream(path_) << text;
  }
  ~TableFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

struct BadTable {
  const char* name;
  const char* text;
  const char* message;
};

class BadCdTableTest : public ::testing::TestWithParam<BadTable> {};

TEST_P(BadCdTableTest, NamesFileAndLine) {
  const TableFile t(GetParam().name, GetParam().text);
  const std::string scenario = R"({"body":{"mass":1,"diameter":0.1},"drag":{"cd_table":")" + t.path() +
                               R"("},"launch":{"speed":10,"angle":30}})";
  const RunResult r = run_traj({"summary", "-"}, scenario);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find(t.path() + GetParam().message), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u);
}

void PrintTo(const BadTable& b, std::ostream* os) { *os << b.name; }

const BadTable kBadTables[] = {
    {"NonMonotonic", "re,cd\n10,0.5\n100,0.4\n50,0.3\n", ":4: Re must increase"},
    {"NegativeCd", "re,cd\n10,0.5\n100,-0.4\n", ":3: Cd must be finite and > 0"},
    {"ZeroRe", "0,0.5\n100,0.4\n", ":1: Re must be finite and > 0"},
    {"MissingColumn", "re,cd\n10,0.5\n100\n", ":3: expected two numbers"},
    {"Text", "re,cd\n10,0.5\nabc,def\n", ":3: expected two numbers"},
    {"OneRow", "re,cd\n10,0.5\n", ": a Cd table needs at least 2 rows"},
    {"Empty", "", ": a Cd table needs at least 2 rows"},
};
INSTANTIATE_TEST_SUITE_P(Cli, BadCdTableTest, ::testing::ValuesIn(kBadTables),
                         [](const auto& info) { return std::string(info.param.name); });

struct BadDrag {
  const char* name;
  const char* scenario;
  const char* message;
};

class BadDragTest : public ::testing::TestWithParam<BadDrag> {};

TEST_P(BadDragTest, OneLineErrorExit2) {
  const RunResult r = run_traj({"run", "-"}, GetParam().scenario);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u);
}

void PrintTo(const BadDrag& b, std::ostream* os) { *os << b.name; }

const BadDrag kBadDrags[] = {
    {"NegativeMass", R"({"body":{"mass":-1,"diameter":0.1},"drag":{"cd":0.5},"launch":{"speed":10}})",
     "body.mass: must be > 0, got -1 kg"},
    {"ZeroArea", R"({"body":{"mass":1,"area":0},"drag":{"cd":0.5},"launch":{"speed":10}})", "body.area: must be > 0"},
    {"NoSize", R"({"body":{"mass":1},"drag":{"cd":0.5},"launch":{"speed":10}})", "body: quadratic drag needs a size"},
    {"NoBody", R"({"drag":{"cd":0.5},"launch":{"speed":10}})", "body: required when drag or spin is on"},
    {"ZeroCd", R"({"body":{"mass":1,"diameter":0.1},"drag":{"cd":0},"launch":{"speed":10}})", "drag.cd: must be > 0"},
    {"NegativeLinear", R"({"body":{"mass":1},"drag":{"linear":-2},"launch":{"speed":10}})",
     "drag.linear: must be > 0"},
    {"UnknownCdName", R"({"body":{"mass":1,"diameter":0.1},"drag":{"cd":"rough"},"launch":{"speed":10}})",
     "drag.cd: expected a number or \"smooth_sphere\""},
    {"TwoModels", R"({"body":{"mass":1,"diameter":0.1},"drag":{"cd":0.5,"linear":1},"launch":{"speed":10}})",
     "give exactly one of linear, cd, cd_table"},
    {"ZeroDensity", R"({"body":{"mass":1,"diameter":0.1},"drag":{"cd":0.5},"atmosphere":{"density":0},"launch":{"speed":10}})",
     "atmosphere.density: must be > 0"},
    {"NegativeViscosity",
     R"({"body":{"mass":1,"diameter":0.1},"drag":{"cd":0.5},"atmosphere":{"viscosity":-1},"launch":{"speed":10}})",
     "atmosphere.viscosity: must be > 0"},
    {"DensityWithIsa",
     R"({"body":{"mass":1,"diameter":0.1},"drag":{"cd":0.5},"atmosphere":{"model":"isa","density":1},"launch":{"speed":10}})",
     "atmosphere.density: not used with model \"isa\""},
    {"WindLayersOrder",
     R"({"wind":{"layers":[{"altitude":10,"velocity":[1,0,0]},{"altitude":5,"velocity":[1,0,0]}]},"launch":{"speed":10}})",
     "wind.layers[1].altitude: layers must be in strictly increasing altitude"},
    {"BadMethod", R"({"launch":{"speed":10},"solver":{"method":"rk45"}})", "solver.method: expected"},
    {"ZeroDt", R"({"launch":{"speed":10},"solver":{"method":"rk4","dt":0}})", "solver.dt: must be > 0"},
};
INSTANTIATE_TEST_SUITE_P(Cli, BadDragTest, ::testing::ValuesIn(kBadDrags),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace traj::test
