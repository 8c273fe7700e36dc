// Interop and files (issue 24, items 4 and 5), each with the command the issue
// found it with: plot reads --header-units CSVs and takes their units, a run
// batch of both unit systems is refused, table and aim say they take one
// scenario, sweep and montecarlo say JSON Lines of several is a batch; files a
// scenario names are found by one rule (relative to the file that names them,
// --set's to the current directory, then TRAJ_DATA_PATH, then the installed
// share/traj/data), and one that cannot be read is exit 3, as README says.
#include <gtest/gtest.h>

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

const std::string kGolf = source_path("scenarios/golf_dop853.json");
const std::string kEnglish = source_path("scenarios/dropped_english.json");
const std::string kSi = source_path("scenarios/same_level_si.json");
const std::string kTwo =
    "{\"name\":\"a\",\"launch\":{\"speed\":50,\"angle\":30}}\n{\"name\":\"b\",\"launch\":{\"speed\":50,\"angle\":60}}\n";

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }


// Refused: exit `rc`, nothing on stdout, stderr exactly `line`.
void expect_refused(const RunResult& r, int rc, const std::string& line) {
  EXPECT_EQ(r.rc, rc) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 300);
  EXPECT_EQ(r.err, line + "\n");
}

// ---- item 4: interop

// traj run … --header-units | traj plot --csv -: "no column 't' (the header has: t[s], …)" before.
TEST(InteropTest, PlotReadsHeaderUnits) {
  const RunResult csv = run_traj({"run", kGolf, "--header-units"});
  ASSERT_EQ(csv.rc, 0) << csv.err;
  ASSERT_EQ(csv.out.rfind("t[s],x[m],y[m],", 0), 0u) << csv.out.substr(0, 80);
  const RunResult r = run_traj({"plot", "--csv", "-"}, csv.out);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(has(r.out, ">x (m)</text>")) << r.out.substr(0, 2000);
  EXPECT_TRUE(has(r.out, ">y (m)</text>"));
}

// An English CSV plotted without --units english was labelled m/s.
TEST(InteropTest, PlotTakesTheUnitsOfTheHeader) {
  const RunResult csv = run_traj({"run", kEnglish, "--header-units"});
  ASSERT_EQ(csv.rc, 0) << csv.err;
  const RunResult r = run_traj({"plot", "--csv", "-", "--x", "t", "--y", "vy"}, csv.out);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(has(r.out, ">vy (ft/s)</text>")) << r.out.substr(0, 2000);
  // Without units in the header, and no --units, the unit is not known: none is printed.
  const RunResult bare = run_traj({"run", kEnglish});
  const RunResult b = run_traj({"plot", "--csv", "-", "--x", "t", "--y", "vy"}, bare.out);
  ASSERT_EQ(b.rc, 0) << b.err;
  EXPECT_FALSE(has(b.out, "(m/s)")) << b.out.substr(0, 2000);
  EXPECT_TRUE(has(b.out, ">vy</text>"));
  // --units that the header contradicts is an error.
  expect_refused(run_traj({"plot", "--csv", "-", "--units", "si"}, csv.out), 2,
                 "traj: --units si: -: the header's units are english");
}

// traj run on a batch of SI and English scenarios wrote m and ft into the same columns.
TEST(InteropTest, RunBatchOfBothUnitSystemsIsRefused) {
  expect_refused(run_traj({"run", kEnglish, kSi}), 2,
                 "traj: run: the scenarios mix unit systems (" + kEnglish + " 'dropped_english' is english, " + kSi +
                     " 'same_level_si' is si) and a CSV column holds one unit: run them apart, or give --format json");
  // JSON says each trajectory's units: both are written.
  const RunResult j = run_traj({"run", kEnglish, kSi, "--format", "json"});
  EXPECT_EQ(j.rc, 0) << j.err;
  EXPECT_EQ(lines(j.out).size(), 2u);
}

// cat two.jsonl | traj table --every 50 said "table takes one scenario", while the help said JSON Lines.
TEST(InteropTest, TableAndAimSayTheyTakeOneScenario) {
  expect_refused(run_traj({"table", "--every", "50"}, kTwo), 2,
                 "traj: table takes one scenario, got 2 (a batch: run table once per scenario)");
  expect_refused(run_traj({"aim", "--target", "100"}, kTwo), 2,
                 "traj: aim takes one scenario, got 2 (a batch: run aim once per scenario)");
  for (const char* cmd : {"table", "aim"}) {
    const RunResult h = run_traj({cmd, "--help"});
    EXPECT_EQ(h.rc, 0);
    EXPECT_TRUE(has(h.out, "One scenario (a JSON object, or JSON Lines or an array holding one)")) << cmd;
    EXPECT_FALSE(has(h.out, "Scenario files (JSON object, array or JSON Lines)")) << cmd;
  }
  // One scenario on a line of JSON Lines is one scenario.
  const RunResult one = run_traj({"table", "--every", "50"}, kTwo.substr(0, kTwo.find('\n') + 1));
  EXPECT_EQ(one.rc, 0) << one.err;
}

// traj sweep two.jsonl reported valid JSON Lines as malformed JSON at two.jsonl:2:1.
TEST(InteropTest, SweepAndMonteCarloRefuseJsonLinesOfSeveral) {
  ScratchDir t{"files"};
  const std::string two = t.write("two.jsonl", kTwo);
  expect_refused(run_traj({"sweep", two, "--vary", "launch.angle=10,20"}), 2,
                 "traj: " + two + ": JSON Lines of several scenarios (line 2 is a second one); sweep varies one "
                 "scenario: give a file of one");
  expect_refused(run_traj({"montecarlo", two, "--samples", "10", "--vary-normal", "launch.speed=50,1"}), 2,
                 "traj: " + two + ": JSON Lines of several scenarios (line 2 is a second one); montecarlo varies one "
                 "scenario: give a file of one");
  const std::string one = t.write("one.jsonl", kTwo.substr(0, kTwo.find('\n') + 1));
  const RunResult s = run_traj({"sweep", one, "--vary", "launch.angle=10,20"});
  EXPECT_EQ(s.rc, 0) << s.err;
  EXPECT_EQ(lines(s.out).size(), 3u);
}

// ---- item 5: files

// A scenario whose rocket flies the motor file `motor`.
std::string rocket(const std::string& motor) {
  return "{\"name\":\"r\",\"body\":{\"mass\":0.05},\"rocket\":{\"motor\":\"" + motor + "\"}}";
}
const std::string kD10 = source_path("data/motors/traj_demo_D10.eng");
const std::string kC6 = source_path("data/motors/traj_demo_C6.eng");

// The summary's total impulse (N·s), which tells the motors apart.
double impulse(const RunResult& r) { return field(r.out, "total_impulse"); }

// Runs traj in `dir` (a child process: the test's own directory is unchanged).
struct InDir {
  explicit InDir(const std::filesystem::path& dir) : old(std::filesystem::current_path()) {
    std::filesystem::current_path(dir);
  }
  ~InDir() { std::filesystem::current_path(old); }
  std::filesystem::path old;
};

// With a file, --set rocket.motor=M.eng was resolved beside the scenario; without one, in the
// current directory. Now --set's file is the current directory's, always.
TEST(FilesTest, SetFileIsRelativeToTheCurrentDirectory) {
  ScratchDir t{"files"};
  std::filesystem::create_directories(t.dir / "sub");
  std::filesystem::copy_file(kD10, t.dir / "sub" / "m.eng");
  std::filesystem::copy_file(kC6, t.dir / "m.eng");
  const std::string scenario = t.write("sub/r.json", rocket("m.eng"));  // beside it: the D10
  const RunResult d10 = run_traj({"summary", scenario});
  ASSERT_EQ(d10.rc, 0) << d10.err;
  const RunResult c6 = run_traj({"summary", "--set", "body.mass=0.05", "--set", "rocket.motor=" + kC6});
  ASSERT_EQ(c6.rc, 0) << c6.err;
  ASSERT_NE(impulse(d10), impulse(c6));
  const InDir here(t.dir);
  const RunResult with_file = run_traj({"summary", "sub/r.json", "--set", "rocket.motor=m.eng"});
  ASSERT_EQ(with_file.rc, 0) << with_file.err;
  EXPECT_EQ(impulse(with_file), impulse(c6));  // the current directory's C6, not the D10 beside the scenario
  const RunResult without = run_traj({"summary", "--set", "body.mass=0.05", "--set", "rocket.motor=m.eng"});
  ASSERT_EQ(without.rc, 0) << without.err;
  EXPECT_EQ(impulse(without), impulse(c6));
}

// TRAJ_DATA_PATH is searched after the directory of the file that names the data file.
TEST(FilesTest, DataPathIsSearched) {
  ScratchDir t{"files"};
  std::filesystem::create_directories(t.dir / "lib" / "motors");
  std::filesystem::copy_file(kC6, t.dir / "lib" / "motors" / "c6.eng");
  const std::string scenario = t.write("sub/r.json", rocket("motors/c6.eng"));
  const RunResult none = run_traj({"summary", scenario});
  EXPECT_EQ(none.rc, 3) << none.err;
  ::setenv("TRAJ_DATA_PATH", ("/no/such/dir:" + (t.dir / "lib").string()).c_str(), 1);
  const RunResult found = run_traj({"summary", scenario});
  ::unsetenv("TRAJ_DATA_PATH");
  ASSERT_EQ(found.rc, 0) << found.err;
  const RunResult c6 = run_traj({"summary", "--set", "body.mass=0.05", "--set", "rocket.motor=" + kC6});
  EXPECT_EQ(impulse(found), impulse(c6));
}

// The installed share/traj/data was never searched: an installed traj (bin/traj beside
// share/traj/data) finds the shipped motors by their names there.
TEST(FilesTest, InstalledDataIsSearched) {
  ScratchDir t{"files"};
  std::filesystem::create_directories(t.dir / "bin");
  std::filesystem::create_directories(t.dir / "share" / "traj" / "data" / "motors");
  std::filesystem::copy_file(TRAJ_EXE, t.dir / "bin" / "traj");
  std::filesystem::copy_file(kC6, t.dir / "share" / "traj" / "data" / "motors" / "traj_demo_C6.eng");
  const std::string scenario = t.write("work/r.json", rocket("motors/traj_demo_C6.eng"));
  const std::string out = (t.dir / "out.json").string();
  const std::string cmd = (t.dir / "bin" / "traj").string() + " summary " + scenario + " > " + out + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_EQ(rc, 0) << text.str();
  const RunResult c6 = run_traj({"summary", "--set", "body.mass=0.05", "--set", "rocket.motor=" + kC6});
  EXPECT_EQ(field(text.str(), "total_impulse"), impulse(c6));
}

// README: an unreadable file is exit 3; a missing motor or cd_table file was exit 2.
TEST(FilesTest, MissingDataFileIsExitThree) {
  expect_refused(run_traj({"summary", "-"}, rocket("/no/such/motor.eng")), 3,
                 "traj: -:1: rocket.motor: /no/such/motor.eng: cannot open: No such file or directory");
  expect_refused(
      run_traj({"run", "-"}, R"({"body":{"mass":1,"diameter":0.1},"drag":{"cd_table":"/no/such.csv"},"launch":{"speed":10}})"),
      3, "traj: -: drag.cd_table: /no/such.csv: cannot open: No such file or directory");
  // A damaged one is invalid input, exit 2, as before.
  ScratchDir t{"files"};
  const std::string bad = t.write("bad.eng", "not a motor\n");
  const RunResult r = run_traj({"summary", "-"}, rocket(bad));
  EXPECT_EQ(r.rc, 2) << r.err;
  // In a batch it is that scenario's error record (exit 4), the others complete.
  const RunResult b = run_traj({"summary", "-"}, rocket("/no/such/motor.eng") + "\n" + "{\"launch\":{\"speed\":10}}\n");
  EXPECT_EQ(b.rc, 4) << b.err;
  EXPECT_EQ(lines(b.out).size(), 2u);
}

}  // namespace
}  // namespace traj::test
