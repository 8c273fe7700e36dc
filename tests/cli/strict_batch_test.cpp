// Batches that cannot lie, and the last strict inputs: each refused or
// corrected input with its exact command, its exit code and its one line.
// Every varied path is checked once on the nominal scenario before the first
// point: a path that cannot apply, a path given twice, a typo in an option
// (exit 2, one line naming the option, nothing on stdout, at once).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "run_traj.hpp"
#include "scratch_dir.hpp"

namespace traj::test {
namespace {

constexpr double kAtOnceS = 0.1;  // s: wall time of a batch refused before its first point

const std::string kGolf = source_path("scenarios/golf_dop853.json");  // wind [x, y, z]

struct Refused {
  const char* name;
  std::vector<std::string> args;
  std::string line;  // the whole stderr line, without "\n"
};

void PrintTo(const Refused& r, std::ostream* os) { *os << r.name; }

class RefusedTest : public ::testing::TestWithParam<Refused> {};

TEST_P(RefusedTest, ExitTwoOneLineNoOutput) {
  const Refused& c = GetParam();
  const RunResult r = run_traj(c.args);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 300);
  EXPECT_EQ(r.err, c.line + "\n");
}

const Refused kRefused[] = {
    // A path that cannot apply to the scenario: wind.from with the wind a vector.
    {"SweepPathThatCannotApply", {"sweep", kGolf, "--vary", "wind.from=0:90:1"},
     "traj: --vary wind.from=0:90:1: wind.from cannot be varied in " + kGolf + ": wind is an array, not an object"},
    {"MonteCarloPathThatCannotApply", {"montecarlo", kGolf, "--samples", "1000", "--vary-normal", "wind.from=90,5"},
     "traj: --vary-normal wind.from=90,5: wind.from cannot be varied in " + kGolf + ": wind is an array, not an object"},
    {"PlotPathThatCannotApply", {"plot", kGolf, "--vary", "wind.from=0,90"},
     "traj: --vary wind.from=0,90: wind.from cannot be varied in " + kGolf + ": wind is an array, not an object"},
    // A path that needs another key the scenario lacks (a wind speed needs its direction).
    {"MonteCarloPathThatNeedsAnother",
     {"montecarlo", source_path("scenarios/rifle_65cm_g7.json"), "--samples", "40", "--vary-normal",
      "launch.speed=2710,10", "--vary-normal", "wind.speed=5,2"},
     "traj: --vary-normal wind.speed=5,2: wind.speed cannot be varied in " +
         source_path("scenarios/rifle_65cm_g7.json") +
         ": wind.from: required with speed (the direction the wind blows from)"},
    // A key that takes no number can never be varied.
    {"SweepFlagPath", {"sweep", kGolf, "--vary", "solver.numeric=0,1"},
     "traj: --vary solver.numeric=0,1: solver.numeric cannot be varied in " + kGolf +
         ": solver.numeric: expected true or false, got the number 1"},
    // The same path twice, across the options.
    {"SweepPathTwice", {"sweep", kGolf, "--vary", "launch.speed=50,60", "--vary", "launch.speed=70,80"},
     "traj: --vary launch.speed=70,80: launch.speed is varied twice (also by --vary launch.speed=50,60)"},
    {"MonteCarloPathTwice",
     {"montecarlo", kGolf, "--samples", "10", "--vary-normal", "launch.speed=70,1", "--vary-uniform",
      "launch.speed=10,11"},
     "traj: --vary-uniform launch.speed=10,11: launch.speed is varied twice (also by --vary-normal launch.speed=70,1)"},
    {"PlotPathTwice", {"plot", kGolf, "--vary", "launch.angle=10", "--vary", "launch.angle=20"},
     "traj: --vary launch.angle=20: launch.angle is varied twice (also by --vary launch.angle=10)"},
    // A typo in an option is the option's, not the file's.
    {"SweepTypo", {"sweep", kGolf, "--vary", "launch.sped=50,60"},
     "traj: --vary launch.sped=50,60: launch.sped: unknown key (did you mean \"speed\"?)"},
    {"MonteCarloTypo", {"montecarlo", kGolf, "--samples", "10", "--vary-uniform", "launch.sped=50,60"},
     "traj: --vary-uniform launch.sped=50,60: launch.sped: unknown key (did you mean \"speed\"?)"},
    {"SetTypoWithFile", {"run", kGolf, "--set", "launch.sped=50"},
     "traj: --set launch.sped=50: launch.sped: unknown key (did you mean \"speed\"?)"},
    {"SetTypoDeepWithFile", {"summary", kGolf, "--set", "wind.layers.0.altitudee=5"},
     "traj: --set wind.layers.0.altitudee=5: wind.layers.0.altitudee: unknown key (did you mean \"altitude\"?)"},
    // An empty column list (an unset "$COLS") is not "every column".
    {"RunEmptyColumns", {"run", kGolf, "--columns", ""},
     "traj run: --columns: give at least one column (leave the option out for every column), got \"\""},
    {"TableEmptyColumns", {"table", kGolf, "--every", "10", "--columns", ""},
     "traj table: --columns: give at least one column (leave the option out for every column), got \"\""},
    // --pretty indents JSON; CSV has nothing to indent.
    {"PrettyWithCsv", {"run", kGolf, "--pretty"}, "traj: --pretty: only with --format json, not csv"},
    {"PrettyWithSweepCsv", {"sweep", kGolf, "--vary", "launch.angle=10", "--pretty"},
     "traj: --pretty: only with --format json, not csv"},
};

INSTANTIATE_TEST_SUITE_P(Cli, RefusedTest, ::testing::ValuesIn(kRefused),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(StrictBatchTest, PathThatCannotApplyIsRefusedAtOnce) {
  const auto start = std::chrono::steady_clock::now();
  const RunResult r = run_traj({"sweep", kGolf, "--vary", "wind.from=0:90:1"});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;  // no per-point warning lines
  EXPECT_TRUE(r.out.empty());
  EXPECT_LT(wall, kAtOnceS);
}

TEST(StrictBatchTest, ValueErrorsStayEachPointsOwn) {
  // launch.angle applies; 95 is out of range at that point only.
  const RunResult r = run_traj({"sweep", kGolf, "--vary", "launch.angle=10,95"});
  EXPECT_EQ(r.rc, 4) << r.err;
  EXPECT_EQ(lines(r.out).size(), 3u) << r.out;  // header, a summary, an error row
  EXPECT_NE(r.err.find("grid point 1 (launch.angle=95)"), std::string::npos) << r.err;
}


std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(StrictBatchTest, OutputNamingAnInputIsRefused) {
  ScratchDir t{"strict"};
  const std::filesystem::path shot = t.dir / "shot.json";
  std::filesystem::copy_file(kGolf, shot);
  const std::string before = read_all(shot);
  const RunResult r = run_traj({"run", shot.string(), "-o", shot.string()});
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_EQ(r.err, "traj: -o " + shot.string() + ": is the input " + shot.string() +
                       "; writing it would replace it (choose another file)\n");
  EXPECT_EQ(read_all(shot), before);
  // Through another name for the same file (a symlink).
  const std::filesystem::path link = t.dir / "link.json";
  std::filesystem::create_symlink(shot, link);
  const RunResult s = run_traj({"summary", shot.string(), "-o", link.string()});
  EXPECT_EQ(s.rc, 2) << s.err;
  EXPECT_EQ(read_all(shot), before);
  // montecarlo's per-sample file and its --merge inputs too.
  const RunResult m = run_traj({"montecarlo", shot.string(), "--samples", "2", "--vary-normal", "launch.speed=70,1",
                                "--samples-out", shot.string()});
  EXPECT_EQ(m.rc, 2) << m.err;
  EXPECT_EQ(m.err, "traj: --samples-out " + shot.string() + ": is the input " + shot.string() +
                       "; writing it would replace it (choose another file)\n");
  EXPECT_EQ(read_all(shot), before);
}

TEST(StrictBatchTest, HeaderOnlyCsvIsNothingToPlot) {
  ScratchDir t{"strict"};
  const std::filesystem::path csv = t.dir / "empty.csv";
  std::ofstream(csv) << "t,x,y,z,vx,vy,vz,speed\n";
  const RunResult r = run_traj({"plot", "--csv", csv.string()});
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, "traj: " + csv.string() + ": a header and no rows: nothing to plot\n");
}

TEST(StrictBatchTest, SamplesWithoutVariationWarn) {
  const RunResult r = run_traj({"montecarlo", kGolf, "--samples", "100"});
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err,
            "traj: warning: --samples 100: no --vary-normal or --vary-uniform, so every sample is the same scenario\n");
  EXPECT_NE(r.out.find("\"samples\":100"), std::string::npos) << r.out;
}

TEST(StrictBatchTest, AimReasonAtSpeedZero) {
  const RunResult r = run_traj({"aim", kGolf, "--set", "launch.speed=0", "--target", "100"});
  EXPECT_EQ(r.rc, 6) << r.err;
  EXPECT_EQ(r.err, "traj: aim: unreachable: the target at 100.0 m is beyond the maximum range at this speed, 0 m\n");
}

TEST(StrictBatchTest, AimReasonAtOverflowingSpeed) {
  const RunResult r = run_traj({"aim", kGolf, "--set", "launch.speed=1e308", "--target", "100"});
  EXPECT_EQ(r.rc, 6) << r.err;
  EXPECT_EQ(r.err,
            "traj: aim: unreachable: no flight at this speed finishes (the scenario's own flight ends non_finite at t = 0 s)\n");
}

TEST(StrictBatchTest, SetNullTakesTheKeyOut) {
  // null in a file is an error (tests/bad_inputs/launch_angle_null.json); on the command line it
  // removes the file's key, so the default applies: the same as never giving it.
  const RunResult without = run_traj({"summary", kGolf, "--set", "wind=null"});
  const RunResult calm = run_traj({"summary", kGolf, "--set", "wind=[0,0,0]"});
  EXPECT_EQ(without.rc, 0) << without.err;
  EXPECT_EQ(calm.rc, 0) << calm.err;
  EXPECT_EQ(without.out, calm.out);
}

// A speed so small that its squares underflow is still the speed of its components: the
// issue's 4e-320 (at 45°: vx = vy = 2.83e-320) printed "speed 0" beside them.
TEST(StrictBatchTest, TinySpeedIsNotZero) {
  constexpr double kSpeed = 4e-320;       // m/s, subnormal: its square is 0 in double
  constexpr double kRelTol = 1e-3;        // subnormals keep ~3 significant digits at this size
  const std::string scenario = R"({"launch":{"speed":4e-320,"angle":45}})";
  const RunResult r = run_traj({"run", "-", "--columns", "t,vx,speed"}, scenario);
  ASSERT_EQ(r.rc, 0) << r.err;
  std::istringstream rows(r.out);
  std::string header, first;
  std::getline(rows, header);
  std::getline(rows, first);
  EXPECT_EQ(header, "t,vx,speed");
  // strtod, not stod: stod throws on a subnormal (ERANGE).
  const double speed = std::strtod(first.substr(first.rfind(',') + 1).c_str(), nullptr);
  EXPECT_NEAR(speed, kSpeed, kRelTol * kSpeed) << first;
}

}  // namespace
}  // namespace traj::test
