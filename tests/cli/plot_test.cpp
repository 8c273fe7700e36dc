// traj plot as a user runs it: views, columns, units in labels, batches, errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_traj.hpp"

namespace traj::test {
namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

TEST(PlotTest, BatchFileDrawsOneCurvePerScenario) {
  const RunResult r = run_traj({"plot", source_path("scenarios/fig6-10_cannon.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count(r.out, "<path class=\"trajectory\""), 3u);
  EXPECT_EQ(count(r.out, "<circle class=\"apex\""), 3u);
  EXPECT_EQ(count(r.out, "<circle class=\"impact\""), 3u);
  EXPECT_TRUE(has(r.out, ">x (ft)</text>"));
  EXPECT_TRUE(has(r.out, ">y (ft)</text>"));
  EXPECT_TRUE(has(r.out, ">no drag</text>"));
  EXPECT_TRUE(has(r.out, ">linear drag k = 30 slug/s</text>"));
  EXPECT_FALSE(has(r.out, "nan"));
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(PlotTest, SeveralFilesAndUnitsOverride) {
  const RunResult r = run_traj({"plot", "--units", "si", source_path("scenarios/same_level_si.json"),
                                source_path("scenarios/same_level_english.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(count(r.out, "<path class=\"trajectory\""), 2u);
  EXPECT_TRUE(has(r.out, ">x (m)</text>"));
  EXPECT_TRUE(has(r.out, ">2 trajectories</text>"));
}

TEST(PlotTest, ColumnAgainstColumn) {
  const RunResult r = run_traj({"plot", source_path("scenarios/fig6-11_terminal.json"), "--x", "t", "--y", "vy"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(has(r.out, ">t (s)</text>"));
  EXPECT_TRUE(has(r.out, ">vy (ft/s)</text>"));
  // Free fall from rest never rises: no apex marker; it lands near -107.25 ft/s, inside the -120 tick.
  EXPECT_EQ(count(r.out, "<circle class=\"apex\""), 0u);
  EXPECT_EQ(count(r.out, "<circle class=\"impact\""), 1u);
  EXPECT_TRUE(has(r.out, ">-120</text>"));
  EXPECT_FALSE(has(r.out, ">-140</text>"));
}

TEST(PlotTest, TopViewAndDragColumns) {
  const RunResult top = run_traj({"plot", "--view", "top", "--set", "launch.speed=40", "--set", "launch.azimuth=5"});
  ASSERT_EQ(top.rc, 0) << top.err;
  EXPECT_TRUE(has(top.out, ">z (m)</text>"));
  const RunResult re = run_traj({"plot", "--x", "t", "--y", "re", "--set", "launch.speed=40", "--set", "drag.cd=0.5",
                                 "--set", "body.mass=0.1", "--set", "body.diameter=0.05"});
  ASSERT_EQ(re.rc, 0) << re.err;
  EXPECT_TRUE(has(re.out, ">re</text>"));
  EXPECT_EQ(count(re.out, "<circle class=\"apex\""), 0u);  // re is not a state column
  EXPECT_EQ(count(re.out, "<circle class=\"impact\""), 1u);
}

TEST(PlotTest, NamesAreEscaped) {
  const RunResult r = run_traj({"plot", "--set", "launch.speed=10", "--set", "name=a<b & \"c\"", "--title", "T<1>"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(has(r.out, "a&lt;b &amp; &quot;c&quot;"));
  EXPECT_TRUE(has(r.out, "<title>T&lt;1&gt;</title>"));
  EXPECT_FALSE(has(r.out, "a<b"));
}

TEST(PlotTest, OutputFile) {
  const std::string path = std::filesystem::temp_directory_path() / "traj_plot_test.svg";
  std::filesystem::remove(path);
  const RunResult r = run_traj({"plot", "-o", path, "--width", "400", "--height", "300", "--set", "launch.speed=10"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_TRUE(has(ss.str(), "width=\"400\" height=\"300\""));
  std::filesystem::remove(path);
}

TEST(PlotTest, ColumnNeedsDrag) {
  const RunResult r = run_traj({"plot", "--y", "cd", "--set", "launch.speed=10"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_TRUE(has(r.err, "column 'cd' (drag coefficient) needs drag")) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
}

TEST(PlotTest, UnknownColumn) {
  const RunResult r = run_traj({"plot", "--y", "vq", "--set", "launch.speed=10"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_TRUE(has(r.err, "unknown column 'vq' (columns: t, x, y, z, vx, vy, vz, speed, re, cd, mach, spin, cl, mass, thrust)")) << r.err;
}

// traj run's CSV back into a picture: the scenario column splits the curves.
TEST(PlotTest, CsvFromRun) {
  const RunResult csv = run_traj({"run", source_path("scenarios/fig6-10_cannon.json")});
  ASSERT_EQ(csv.rc, 0) << csv.err;
  const RunResult r = run_traj({"plot", "--csv", "-", "--units", "english", "--x", "t", "--y", "speed"}, csv.out);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(count(r.out, "<path class=\"trajectory\""), 3u);
  EXPECT_TRUE(has(r.out, ">speed (ft/s)</text>"));
  EXPECT_TRUE(has(r.out, ">linear drag k = 10 slug/s</text>"));
  EXPECT_EQ(count(r.out, "<circle class=\"impact\""), 0u);
  // One scenario: no scenario column, one curve named after the file.
  const RunResult one = run_traj({"run", "--set", "launch.speed=10"});
  const RunResult r1 = run_traj({"plot", "--csv", "-"}, one.out);
  ASSERT_EQ(r1.rc, 0) << r1.err;
  EXPECT_EQ(count(r1.out, "<path class=\"trajectory\""), 1u);
  EXPECT_TRUE(has(r1.out, ">stdin</text>"));
}

TEST(PlotTest, CsvErrorsNameTheLine) {
  struct Case {
    std::vector<std::string> args;
    std::string text;
    const char* message;
  };
  const Case cases[] = {
      {{"plot", "--csv", "-"}, "t,x,y\n0,0,0\n1,2\n", "-:3: 2 fields, the header has 3"},
      {{"plot", "--csv", "-"}, "t,x,y\n0,0,abc\n", "-:2: column 'y': not a number: \"abc\""},
      {{"plot", "--csv", "-", "--y", "vq"}, "t,x,y\n0,0,0\n", "-: no column 'vq' (the header has: t, x, y)"},
      {{"plot", "--csv", "-"}, "", "-: empty: expected a header row"},
      {{"plot", "--csv", "-"}, "t,x,y,scenario\n0,0,0,\"a\n", "-:2: unterminated quoted field"},
      {{"plot", "--csv", "-", "--set", "launch.speed=1"}, "t,x,y\n", "not both"},
      // Non-finite cells: traj never writes them, and no picture can place them.
      {{"plot", "--csv", "-"}, "t,x,y\n0,0,0\n1,1,nan\n", "-:3: column 'y': not a finite number: \"nan\""},
      {{"plot", "--csv", "-"}, "t,x,y\n0,inf,0\n", "-:2: column 'x': not a finite number: \"inf\""},
      {{"plot", "--csv", "-", "--x", "t"}, "t,x,y\n-Infinity,0,0\n", "-:2: column 't': not a finite number"},
      {{"plot", "--csv", "-"}, "t,x,y\n0,0,1e999\n", "-:2: column 'y': not a number: \"1e999\""},
  };
  for (const Case& c : cases) {
    const RunResult r = run_traj(c.args, c.text);
    EXPECT_EQ(r.rc, 2) << c.message;
    EXPECT_TRUE(r.out.empty());
    EXPECT_TRUE(has(r.err, c.message)) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  }
  EXPECT_EQ(run_traj({"plot", "--csv", "/nonexistent/t.csv"}).rc, 3);
}

TEST(PlotTest, BadScenarioWritesNothing) {
  const RunResult r = run_traj({"plot", "--set", "launch.speed=-1"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace traj::test

namespace traj::test {
namespace {

// traj plot over a sweep: one curve per grid point, named by its values.
TEST(PlotSweepTest, OneCurvePerPoint) {
  const RunResult r = run_traj({"plot", "--set", "launch.speed=50", "--vary", "launch.angle=15:75:15", "--vary",
                                "gravity=9.8,3.7"});
  ASSERT_EQ(r.rc, 0) << r.err;
  std::size_t curves = 0;
  for (std::size_t p = r.out.find("class=\"trajectory\""); p != std::string::npos;
       p = r.out.find("class=\"trajectory\"", p + 1))
    ++curves;
  EXPECT_EQ(curves, 10u);  // 5 angles x 2 gravities
  EXPECT_NE(r.out.find("launch.angle=45 gravity=3.7"), std::string::npos);
}

TEST(PlotSweepTest, TooManyCurvesIsAnError) {
  const RunResult r = run_traj({"plot", "--set", "launch.speed=50", "--vary", "launch.angle=0:80:0.01"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("8001 curves; at most 1000"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace traj::test
