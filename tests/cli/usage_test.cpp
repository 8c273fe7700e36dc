// The command line as an input: usage errors are exit 2 with one line naming
// the argument (and a "did you mean"), help and version exit 0, values take
// units wherever they go, --precision rounds what is printed, sample times
// are clean decimals, and aim answers far targets plainly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_traj.hpp"

namespace traj::test {
namespace {

constexpr double kUlps = 1e-12;        // relative: the same value by another unit route
constexpr double kTerminalTol = 1e-9;  // relative: terminal velocity from converted inputs

// The number after "key": in a JSON line (NaN when absent).
struct Usage {
  const char* name;
  std::vector<std::string> args;
  const char* line;  // the whole stderr line
};

void PrintTo(const Usage& u, std::ostream* os) { *os << u.name; }

class UsageErrorTest : public ::testing::TestWithParam<Usage> {};

TEST_P(UsageErrorTest, ExitTwoAndOneLineNamingTheArgument) {
  const Usage& u = GetParam();
  const RunResult r = run_traj(u.args);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err, std::string(u.line) + "\n");
}

const std::string kSpeed = "launch.speed=50";

const Usage kUsage[] = {
    {"UnknownSubcommand", {"summry", "x.json"}, "traj: unknown subcommand \"summry\"; did you mean \"summary\"?"},
    {"UnknownSubcommandNothingClose", {"frobnicate"},
     "traj: unknown subcommand \"frobnicate\" (subcommands: run, summary, terminal, plot, sweep, aim, montecarlo, table, schema, help)"},
    {"NoSubcommand", {},
     "traj: give a subcommand: run, summary, terminal, plot, sweep, aim, montecarlo, table, schema, help (traj help SUBCOMMAND lists its "
     "options)"},
    {"UnknownOption", {"run", "--formt", "csv"}, "traj run: unknown option \"--formt\"; did you mean \"--format\"?"},
    {"UnknownOptionWithValue", {"sweep", "--formt=csv"}, "traj sweep: unknown option \"--formt\"; did you mean \"--format\"?"},
    {"UnknownOptionFarFromAny", {"sweep", "--vary-normal=x"}, "traj sweep: unknown option \"--vary-normal\""},
    {"UnknownOptionNothingClose", {"run", "--zzzzzzzz"}, "traj run: unknown option \"--zzzzzzzz\""},
    {"UnknownShortOption", {"run", "-x"}, "traj run: unknown option \"-x\""},
    {"UnknownTopLevelOption", {"--formt"}, "traj: unknown option \"--formt\""},
    {"UnknownOptionBeforeMissingRequired", {"sweep", "--vray", "launch.angle=1:2:1"},
     "traj sweep: unknown option \"--vray\"; did you mean \"--vary\"?"},
    {"ExtraPositional", {"terminal", "extra"}, "traj terminal: unexpected argument \"extra\""},
    {"MissingValue", {"run", "--interval"}, "traj run: --interval: missing value (TIME)"},
    {"ValueLooksLikeAnOption", {"summary", "-j", "--format", "csv"},
     "traj summary: --jobs: must be a whole number from 0 to 1024, got \"--format\""},
    {"IntervalZero", {"run", "--set", kSpeed, "--interval", "0"}, "traj run: --interval: must be > 0 s, got 0"},
    {"IntervalNegative", {"plot", "--set", kSpeed, "--interval", "-1 ms"}, "traj plot: --interval: must be > 0 s, got -1 ms"},
    {"IntervalWrongUnit", {"run", "--set", kSpeed, "--interval", "5kg"},
     "traj run: --interval: unit \"kg\" is a mass, expected a time (e.g. s)"},
    {"IntervalNotANumber", {"run", "--set", kSpeed, "--interval", "soon"},
     "traj run: --interval: expected a number with a unit (e.g. \"12 s\"), got \"soon\""},
    {"NotOneOf", {"run", "--format", "xml"}, "traj run: --format: must be one of csv, json, got \"xml\""},
    {"NotOneOfClose", {"summary", "--format", "jsn"}, "traj summary: --format: must be one of json, csv, got \"jsn\"; did you mean \"json\"?"},
    {"SolverClose", {"run", "--solver", "nmeric"},
     "traj run: --solver: must be one of auto, analytic, numeric, got \"nmeric\"; did you mean \"numeric\"?"},
    {"WrongType", {"summary", "-j", "abc"}, "traj summary: --jobs: must be a whole number from 0 to 1024, got \"abc\""},
    {"OutOfRange", {"plot", "--width", "5"}, "traj plot: --width: must be a whole number from 200 to 10000, got \"5\""},
    {"NegativeCount", {"montecarlo", "--samples", "-5"},
     "traj montecarlo: --samples: must be a whole number >= 1 (below 2^64), got \"-5\""},
    {"PrecisionTooSmall", {"summary", "--precision", "0"}, "traj summary: --precision: must be a whole number from 1 to 17, got \"0\""},
    {"PrecisionTooLarge", {"aim", "--precision", "18"}, "traj aim: --precision: must be a whole number from 1 to 17, got \"18\""},
    {"FlagWithValue", {"aim", "--max-range=maybe"}, "traj aim: --max-range: a flag takes no value, got \"maybe\""},
    {"Excluded", {"terminal", "--mass", "1", "--cd", "1", "--area", "0.7", "--diameter", "1"},
     "traj terminal: --diameter and --area: give one, not both"},
    {"Required", {"sweep", "--set", kSpeed}, "traj sweep: --vary is required (KEY=SPEC)"},
    {"HelpUnknown", {"help", "nosuch"},
     "traj help: unknown subcommand \"nosuch\" (subcommands: run, summary, terminal, plot, sweep, aim, montecarlo, table, schema, help)"},
    {"HelpClose", {"help", "summry"}, "traj help: unknown subcommand \"summry\"; did you mean \"summary\"?"},
    {"SchemaExtra", {"schema", "extra"}, "traj schema: unexpected argument \"extra\""},
    {"CompletionNoShell", {"completion"}, "traj completion: shell is required (SHELL:{bash,zsh})"},
    {"CompletionUnknownShell", {"completion", "fish"},
     "traj completion: shell: must be one of bash, zsh, got \"fish\"; did you mean \"bash\"?"},
    // Values with units of the wrong dimension, or mixed with bare numbers, name the option.
    {"VaryWrongUnit", {"sweep", "--set", kSpeed, "--vary", "launch.speed=50 kg,60 kg"},
     "traj: --vary launch.speed=50 kg,60 kg: unit \"kg\" is a mass, expected a speed (e.g. m/s)"},
    {"VaryUnitOnSomeValues", {"sweep", "--set", kSpeed, "--vary", "launch.speed=50,60 mph"},
     "traj: --vary launch.speed=50,60 mph: give a unit on every value or on none (bare numbers are in the scenario's si "
     "units)"},
    {"VaryRangeTwoUnits", {"plot", "--set", kSpeed, "--vary", "launch.speed=50 mph:80 km/h:5 mph"},
     "traj: --vary launch.speed=50 mph:80 km/h:5 mph: give start, stop and step in one unit"},
    {"VaryNormalWrongUnit", {"montecarlo", "--set", kSpeed, "--samples", "5", "--vary-normal", "launch.angle=45 deg,1 m"},
     "traj: --vary-normal launch.angle=45 deg,1 m: unit \"m\" is a length, expected an angle (e.g. deg)"},
    {"VaryUniformUnitOnOne", {"montecarlo", "--set", kSpeed, "--samples", "5", "--vary-uniform", "launch.angle=30 deg,40"},
     "traj: --vary-uniform launch.angle=30 deg,40: give a unit on both values or on none (bare numbers are in the scenario's si "
     "units)"},
    {"TerminalWrongUnit", {"terminal", "--mass", "80 m", "--area", "0.7", "--cd", "1"},
     "traj: --mass: unit \"m\" is a length, expected a mass (e.g. kg)"},
    {"MissToleranceZero", {"aim", "--set", kSpeed, "--target", "100", "--miss-tolerance", "0 mm"},
     "traj: --miss-tolerance: must be > 0 m, got 0 mm"},
};

INSTANTIATE_TEST_SUITE_P(Cli, UsageErrorTest, ::testing::ValuesIn(kUsage),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(UsageTest, HelpAndVersionExitZero) {
  const RunResult top = run_traj({"help"});
  EXPECT_EQ(top.rc, 0) << top.err;
  EXPECT_NE(top.out.find("Subcommands:"), std::string::npos) << top.out;
  EXPECT_NE(top.out.find("montecarlo"), std::string::npos) << top.out;
  EXPECT_EQ(run_traj({"--help"}).out, top.out);
  const RunResult run = run_traj({"help", "run"});
  EXPECT_EQ(run.rc, 0) << run.err;
  EXPECT_NE(run.out.find("Usage: traj run"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("--precision"), std::string::npos) << run.out;
  EXPECT_EQ(run_traj({"run", "--help"}).out, run.out);
  const RunResult v = run_traj({"--version"});
  EXPECT_EQ(v.rc, 0);
  EXPECT_EQ(v.out, "traj 0.1.0\n");
}

// The sweep row of "50 mph" is the summary of --set launch.speed="50 mph",
// number for number, after the varied value (22.352 m/s).
TEST(UsageTest, VaryWithUnitsIsSetWithUnits) {
  const std::string golf =
      R"({"name":"golf","body":{"mass":0.0459,"diameter":0.0427},"drag":{"cd":0.25},"launch":{"speed":70,"angle":12},"wind":[0,0,3]})";
  const RunResult sweep = run_traj({"sweep", "-", "--vary", "launch.speed=50 mph,60 mph"}, golf);
  ASSERT_EQ(sweep.rc, 0) << sweep.err;
  const auto rows = lines(sweep.out);
  ASSERT_EQ(rows.size(), 3u) << sweep.out;
  const char* speeds[] = {"50 mph", "60 mph"};
  const char* si[] = {"22.352,", "26.8224,"};
  for (int i = 0; i < 2; ++i) {
    const RunResult set =
        run_traj({"summary", "-", "--format", "csv", "--set", std::string("launch.speed=") + speeds[i]}, golf);
    ASSERT_EQ(set.rc, 0) << set.err;
    EXPECT_EQ(rows[1 + i], si[i] + lines(set.out).at(1));
  }
  // The same points as a range in mph.
  const RunResult range = run_traj({"sweep", "-", "--vary", "launch.speed=50 mph:60 mph:10 mph"}, golf);
  EXPECT_EQ(range.out, sweep.out);
  // An angle in radians, and one in the system's own unit (exactly 30).
  const RunResult angles = run_traj({"sweep", "-", "--vary", "launch.angle=0.2 rad,30 deg"}, golf);
  ASSERT_EQ(angles.rc, 0) << angles.err;
  EXPECT_NEAR(std::strtod(lines(angles.out).at(1).c_str(), nullptr), 0.2 * 180 / M_PI, 1e-12);
  EXPECT_EQ(lines(angles.out).at(2).substr(0, 3), "30,");
}

// In an English scenario a unit string is converted to ft/s; the bare value in ft/s gives the same flights.
TEST(UsageTest, VaryWithUnitsInEnglishScenarios) {
  const std::string fly = R"({"units":"english","body":{"mass":"0.145 kg","diameter":"74 mm"},"launch":{"speed":"100 mph","angle":28,"height":"3 ft"},"drag":{"cd":0.35}})";
  const RunResult a = run_traj({"sweep", "-", "--vary", "launch.speed=30 m/s,40 m/s", "--format", "json"}, fly);
  const RunResult b = run_traj({"sweep", "-", "--vary", "launch.speed=98.42519685039369,131.23359580052494", "--format", "json"}, fly);
  ASSERT_EQ(a.rc, 0) << a.err;
  ASSERT_EQ(b.rc, 0) << b.err;
  const auto la = lines(a.out), lb = lines(b.out);
  ASSERT_EQ(la.size(), 2u);
  ASSERT_EQ(lb.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(field(la[i], "launch.speed"), field(lb[i], "launch.speed"), kUlps * 200);
    EXPECT_NEAR(field(la[i], "range"), field(lb[i], "range"), kUlps * 500);
  }
  // Monte Carlo: mean and sd with units, against the same in ft/s.
  const RunResult mu = run_traj({"montecarlo", "-", "--samples", "50", "--vary-normal", "launch.speed=45 m/s,1.5 m/s",
                                 "--vary-uniform", "launch.angle=26 deg,30 deg"},
                                fly);
  const RunResult mb = run_traj({"montecarlo", "-", "--samples", "50", "--vary-normal",
                                 "launch.speed=147.63779527559055,4.921259842519685", "--vary-uniform", "launch.angle=26,30"},
                                fly);
  ASSERT_EQ(mu.rc, 0) << mu.err;
  ASSERT_EQ(mb.rc, 0) << mb.err;
  EXPECT_NEAR(field(mu.out, "mean"), field(mb.out, "mean"), kUlps * 400);
  EXPECT_GT(field(mu.out, "mean"), 100.0);  // ft: a real flight, not zeros
}

TEST(UsageTest, SweepWithUnitsIntoAFile) {
  const std::string path = std::filesystem::temp_directory_path() / "traj_usage_sweep.csv";
  const std::vector<std::string> args{"sweep", "--set", "launch.speed=30", "--vary", "launch.angle=10 deg:50 deg:20 deg",
                                      "--precision", "4"};
  const RunResult to_stdout = run_traj(args);
  std::vector<std::string> with_o = args;
  with_o.insert(with_o.end(), {"-o", path});
  const RunResult to_file = run_traj(with_o);
  ASSERT_EQ(to_file.rc, 0) << to_file.err;
  std::ifstream f(path);
  std::stringstream text;
  text << f.rdbuf();
  EXPECT_EQ(text.str(), to_stdout.out);
  EXPECT_EQ(lines(text.str()).size(), 4u);
  std::filesystem::remove(path);
}

TEST(UsageTest, IntervalTakesUnits) {
  const std::vector<std::string> base{"run", "--set", "launch.speed=10", "--set", "launch.angle=45", "--interval"};
  const RunResult bare = run_traj({base[0], base[1], base[2], base[3], base[4], base[5], "0.05"});
  ASSERT_EQ(bare.rc, 0) << bare.err;
  for (const char* t : {"50 ms", "50ms", "0.05 s"}) {
    std::vector<std::string> a = base;
    a.push_back(t);
    EXPECT_EQ(run_traj(a).out, bare.out) << t;
  }
}

// t = i * interval rounded to the interval's decimals: df[df.t == 0.3] finds the row.
TEST(UsageTest, SampleTimesAreCleanDecimals) {
  for (const char* solver : {"analytic", "numeric"}) {
    const RunResult r = run_traj({"run", "--set", "launch.speed=10", "--set", "launch.angle=45", "--interval", "0.1",
                                  "--solver", solver});
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_GT(rows.size(), 12u);
    EXPECT_EQ(rows[4].substr(0, 4), "0.3,") << solver;
    for (std::size_t i = 1; i + 1 < rows.size(); ++i) {  // the last row is the impact
      const std::string t = rows[i].substr(0, rows[i].find(','));
      EXPECT_LE(t.size() - std::min(t.size(), t.find('.') + 1), 1u) << solver << " row " << i << ": " << t;
      EXPECT_EQ(std::strtod(t.c_str(), nullptr), static_cast<double>(i - 1) / 10.0) << t;
    }
  }
}

// --precision 3: every number of the output has at most 3 significant digits, close to the full one.
TEST(UsageTest, PrecisionRoundsEveryNumberPrinted) {
  const std::vector<std::string> s{"--set", "launch.speed=33.3333", "--set", "launch.angle=41.1"};
  auto with = [&](std::vector<std::string> a, std::vector<std::string> extra) {
    a.insert(a.end(), s.begin(), s.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return run_traj(a);
  };
  const RunResult full = with({"summary"}, {});
  const RunResult three = with({"summary"}, {"--precision", "3"});
  ASSERT_EQ(three.rc, 0) << three.err;
  EXPECT_EQ(field(three.out, "range"), 112.0);  // 112.33 m
  EXPECT_NEAR(field(three.out, "range"), field(full.out, "range"), 0.5);
  EXPECT_EQ(field(three.out, "time_of_flight"), 4.47);  // 4.4719 s
  const RunResult csv = with({"run"}, {"--precision", "3", "--interval", "0.7"});
  ASSERT_EQ(csv.rc, 0) << csv.err;
  for (const std::string& row : lines(csv.out)) {
    if (row[0] == 't') continue;
    for (std::string cell : split_csv(row)) {
      if (cell[0] == '-') cell.erase(0, 1);
      const std::string mantissa = cell.substr(0, cell.find('e'));
      std::string digits;
      for (char c : mantissa)
        if (c != '.') digits += c;
      digits.erase(0, std::min(digits.size(), digits.find_first_not_of('0')));
      EXPECT_LE(digits.size(), 3u) << row;
    }
  }
  for (const std::vector<std::string>& cmd : std::vector<std::vector<std::string>>{
           {"aim", "--target", "100"}, {"sweep", "--vary", "launch.angle=30,40"}}) {
    const RunResult r = with(cmd, {"--precision", "2"});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(r.out.find("0000"), std::string::npos) << r.out;
  }
  const RunResult t = run_traj({"terminal", "--mass", "80", "--area", "0.7", "--cd", "1", "--precision", "4", "--format", "csv"});
  ASSERT_EQ(t.rc, 0) << t.err;
  EXPECT_EQ(lines(t.out).at(1), "42.76,m/s,95.66,153.9");  // sqrt(2 * 80 * 9.8 / (1.225 * 0.7)) = 42.762 m/s
}

// Per-sample files stay exact whatever --precision says, so --merge reproduces the run.
TEST(UsageTest, PrecisionLeavesPerSampleFilesExact) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string a = dir / "traj_usage_samples_a.jsonl", b = dir / "traj_usage_samples_b.jsonl";
  const std::vector<std::string> mc{"montecarlo", "--set", "launch.speed=30", "--samples", "20",
                                    "--vary-normal", "launch.angle=40,2"};
  std::vector<std::string> ra = mc, rb = mc;
  ra.insert(ra.end(), {"--samples-out", a});
  rb.insert(rb.end(), {"--samples-out", b, "--precision", "3"});
  const RunResult full = run_traj(ra), three = run_traj(rb);
  ASSERT_EQ(full.rc, 0) << full.err;
  ASSERT_EQ(three.rc, 0) << three.err;
  std::ifstream fa(a), fb(b);
  std::stringstream ta, tb;
  ta << fa.rdbuf();
  tb << fb.rdbuf();
  EXPECT_EQ(ta.str(), tb.str());
  EXPECT_NEAR(field(three.out, "mean"), field(full.out, "mean"), 0.5);
  const RunResult merged = run_traj({"montecarlo", "--merge", b, "--precision", "3"});
  EXPECT_EQ(merged.out.substr(merged.out.find("\"samples\"")), three.out.substr(three.out.find("\"samples\"")));
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(UsageTest, TerminalTakesUnits) {
  const RunResult si = run_traj({"terminal", "--mass", "80", "--area", "0.7", "--cd", "1"});
  ASSERT_EQ(si.rc, 0) << si.err;
  const double vt = field(si.out, "terminal_velocity");
  EXPECT_NEAR(vt, std::sqrt(2 * 80 * 9.8 / (1.225 * 0.7 * 1.0)), kTerminalTol * vt);
  const RunResult units = run_traj({"terminal", "--mass", "80000 g", "--area", "7000 cm^2", "--cd", "1", "--density",
                                    "0.001225 g/cm^3", "--gravity", "9.8 m/s^2"});
  ASSERT_EQ(units.rc, 0) << units.err;
  EXPECT_NEAR(field(units.out, "terminal_velocity"), vt, kTerminalTol * vt);
  const RunResult english = run_traj({"terminal", "--units", "english", "--mass", "80 kg", "--diameter", "944.1 mm",
                                      "--cd", "1", "--density", "1.225 kg/m^3", "--gravity", "9.8 m/s^2"});
  ASSERT_EQ(english.rc, 0) << english.err;
  // Area pi (0.9441 m)^2 / 4 = 0.70004 m^2: the same fall in ft/s.
  const double vt_d = std::sqrt(2 * 80 * 9.8 / (1.225 * M_PI * 0.9441 * 0.9441 / 4));
  EXPECT_NEAR(field(english.out, "terminal_velocity"), vt_d / 0.3048, kTerminalTol * vt_d / 0.3048);
}

TEST(UsageTest, AimFarBeyondTheMaximumRange) {
  const char* kWhy = "traj: aim: unreachable: the target at 1e+20 m is beyond the maximum range at this speed, 255.1 m at 45.0°\n";
  for (const char* target : {"1e20", "-1e20", "1e20 m"}) {
    const RunResult r = run_traj({"aim", "--set", "launch.speed=50", "--target", target});
    EXPECT_EQ(r.rc, 6) << target;
    EXPECT_EQ(r.err, kWhy) << target;
    EXPECT_NEAR(field(r.out, "max_range"), 50.0 * 50.0 / 9.8, 1e-6) << r.out;
  }
  // A plane 5 m up: the best range there, not the ground's.
  const RunResult up = run_traj({"aim", "--set", "launch.speed=50", "--target", "1e300,5"});
  EXPECT_EQ(up.rc, 6);
  EXPECT_NE(up.err.find("the target at 1e+300 m is beyond the maximum range at this speed, 250.1 m at 45.6°"),
            std::string::npos)
      << up.err;
  const RunResult huge = run_traj({"aim", "--set", "launch.speed=50", "--target", "1.7e308,0,1.7e308"});
  EXPECT_EQ(huge.rc, 6);
  EXPECT_NE(huge.err.find("the target at over 1.8e+308 m is beyond"), std::string::npos) << huge.err;
  const RunResult height = run_traj({"aim", "--set", "launch.speed=50", "--target", "100,1e20"});
  EXPECT_EQ(height.rc, 6);
  EXPECT_EQ(height.err, "traj: aim: unreachable: the target height 1e+20 m is above every apex at this speed\n");
  for (const char* bad : {"nan", "inf", "1e400"}) {
    const RunResult r = run_traj({"aim", "--set", "launch.speed=50", "--target", bad});
    EXPECT_EQ(r.rc, 2) << bad;
    EXPECT_NE(r.err.find(std::string("--target ") + bad), std::string::npos) << r.err;
  }
  const RunResult tol = run_traj({"aim", "--set", "launch.speed=50", "--target", "200", "--miss-tolerance", "1 mm"});
  EXPECT_EQ(tol.rc, 0) << tol.err;
  EXPECT_LE(field(tol.out, "miss"), 1e-3);
}

}  // namespace
}  // namespace traj::test
