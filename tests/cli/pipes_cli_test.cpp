// Pipes through the CLI: stdin when no file is given, traj run over JSON
// Lines and arrays (CSV with a scenario column, JSON Lines), --columns,
// --pretty, --header-units (SI and English), traj's own outputs piped back
// into summary, -o to a file and /dev/full, and the error paths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "book_formulas.hpp"
#include "run_traj.hpp"

namespace traj::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = 9.8;                  // m/s^2, the default gravity
constexpr double kGft = 32.2;               // ft/s^2, the default gravity in English units
constexpr double kRel = 1e-9;               // printed numbers are exact (shortest round trip)

// Two scenarios as JSON Lines: one SI, one English.
const std::string kTwoLines =
    "{\"name\":\"a\",\"launch\":{\"speed\":20,\"angle\":30}}\n"
    "{\"name\":\"b\",\"units\":\"english\",\"launch\":{\"speed\":60,\"angle\":45}}\n";
// The same two as a JSON array, over several lines.
const std::string kTwoArray =
    "[\n {\"name\":\"a\",\"launch\":{\"speed\":20,\"angle\":30}},\n"
    " {\"name\":\"b\",\"units\":\"english\",\"launch\":{\"speed\":60,\"angle\":45}}\n]\n";

// The same, both in English units: one CSV holds one unit system (a run of both is refused).
std::string english(std::string scenarios) {
  for (std::size_t at = 0; (at = scenarios.find("{\"name\":\"a\",", at)) != std::string::npos;) {
    scenarios.insert(at + 12, "\"units\":\"english\",");
    at += 12;
  }
  return scenarios;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The last row of scenario `name` in a run CSV with a scenario column.
std::string last_row(const std::string& csv, const std::string& name) {
  std::string last;
  for (const std::string& l : lines(csv))
    if (l.size() > name.size() && l.compare(l.size() - name.size() - 1, std::string::npos, "," + name) == 0) last = l;
  return last;
}

TEST(Pipes, RunReadsJsonLinesAndArraysFromStdinWithoutDash) {
  for (const std::string& input : {kTwoLines, kTwoArray}) {
    const RunResult r = run_traj({"run", "--interval", "0.5"}, english(input));  // no file: stdin, as with '-'
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto ls = lines(r.out);
    ASSERT_FALSE(ls.empty());
    EXPECT_EQ(ls[0], "t,x,y,z,vx,vy,vz,speed,scenario");
    // Each scenario lands at the vacuum range.
    const double ra = book::table_6_1::R(20, 30 * kDeg, book::table_6_1::T(20, 30 * kDeg, kGft));
    const double rb = book::table_6_1::R(60, 45 * kDeg, book::table_6_1::T(60, 45 * kDeg, kGft));
    EXPECT_NEAR(csv_value(ls[0], last_row(r.out, "a"), "x"), ra, kRel * ra);
    EXPECT_NEAR(csv_value(ls[0], last_row(r.out, "b"), "x"), rb, kRel * rb);
  }
}

TEST(Pipes, RunJsonOfSeveralIsJsonLines) {
  const RunResult r = run_traj({"run", "--format", "json", "-"}, kTwoLines);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 2u) << r.out;
  const auto b = nlohmann::json::parse(ls[1]);
  EXPECT_EQ(b["summary"]["name"], "b");
  EXPECT_EQ(b["summary"]["units"], "english");
  const double rb = book::table_6_1::R(60, 45 * kDeg, book::table_6_1::T(60, 45 * kDeg, kGft));
  EXPECT_NEAR(b["summary"]["range"].get<double>(), rb, kRel * rb);
  EXPECT_TRUE(b["trajectory"].is_array());
}

TEST(Pipes, RunOutputIntoSummarySaysWhatItIs) {
  const RunResult run = run_traj({"run", "--format", "json", "--set", "launch.speed=10"});
  ASSERT_EQ(run.rc, 0) << run.err;
  const RunResult r = run_traj({"summary"}, run.out);
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_TRUE(has(r.err, "-:1: this is traj run's output (a \"summary\"/\"trajectory\" object), not a scenario"))
      << r.err;
  // A batch of them: an error record each (exit 4), as for any bad entry.
  const RunResult two = run_traj({"run", "--format", "json", "-"}, kTwoLines);
  const RunResult rs = run_traj({"summary"}, two.out);
  EXPECT_EQ(rs.rc, 4) << rs.err;
  EXPECT_EQ(lines(rs.out).size(), 2u);
  EXPECT_TRUE(has(rs.out, "-:2: this is traj run's output")) << rs.out;
}

TEST(Pipes, SummaryOutputIntoSummarySaysWhatItIs) {
  const RunResult sum = run_traj({"summary", "--set", "launch.speed=10"});
  ASSERT_EQ(sum.rc, 0) << sum.err;
  const RunResult r = run_traj({"summary", "-"}, sum.out);
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(has(r.err, "-:1: this is traj summary's output (a summary record), not a scenario")) << r.err;
}

TEST(Pipes, NoFileAndEmptyStdinIsTheUsageError) {
  for (const char* cmd : {"run", "summary", "table", "sweep", "aim", "montecarlo"}) {
    std::vector<std::string> args{cmd};
    if (std::string(cmd) == "table") args.insert(args.end(), {"--every", "10"});
    if (std::string(cmd) == "sweep") args.insert(args.end(), {"--vary", "launch.angle=10,20"});
    if (std::string(cmd) == "aim") args.insert(args.end(), {"--target", "10"});
    if (std::string(cmd) == "montecarlo") args.insert(args.end(), {"--samples", "2"});
    const RunResult r = run_traj(args, "");
    EXPECT_EQ(r.rc, 2) << cmd << ": " << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_TRUE(has(r.err, "no scenario: stdin is empty")) << cmd << ": " << r.err;
  }
}

TEST(Pipes, StdinWithoutDashForSweepTableAimPlot) {
  const std::string one = "{\"launch\":{\"speed\":20,\"angle\":30}}\n";
  const RunResult sw = run_traj({"sweep", "--vary", "launch.angle=30,45"}, one);
  EXPECT_EQ(sw.rc, 0) << sw.err;
  EXPECT_EQ(lines(sw.out).size(), 3u);
  const RunResult t = run_traj({"table", "--every", "10", "--to", "30"}, one);
  EXPECT_EQ(t.rc, 0) << t.err;
  EXPECT_EQ(lines(t.out).size(), 4u);
  const RunResult a = run_traj({"aim", "--target", "30"}, one);
  EXPECT_EQ(a.rc, 0) << a.err;
  const RunResult p = run_traj({"plot"}, one);
  EXPECT_EQ(p.rc, 0) << p.err;
  EXPECT_TRUE(has(p.out, "<svg"));
}

TEST(Pipes, ColumnsSelectAndOrderCsvAndJson) {
  const RunResult r = run_traj({"run", "--columns", "y,t", "--interval", "0.5", "--set", "launch.speed=20",
                                "--set", "launch.angle=30"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_GE(ls.size(), 3u);
  EXPECT_EQ(ls[0], "y,t");
  const double y = book::table_6_1::y(20, 30 * kDeg, kG, 0.5);
  EXPECT_NEAR(csv_value(ls[0], ls[2], "y"), y, kRel * y);
  EXPECT_EQ(split_csv(ls[2]).size(), 2u);

  const RunResult j = run_traj({"run", "--format", "json", "--columns", "t,speed", "--set", "launch.speed=20"});
  ASSERT_EQ(j.rc, 0) << j.err;
  const auto row = nlohmann::json::parse(j.out)["trajectory"][0];
  EXPECT_EQ(row.size(), 2u);
  EXPECT_TRUE(has(j.out, "\"trajectory\":[{\"t\":0,\"speed\":")) << j.out;  // in the order given
  EXPECT_NEAR(row["speed"].get<double>(), 20.0, kRel * 20.0);

  // A batch: the scenario column only where asked for.
  const RunResult b = run_traj({"run", "--columns", "scenario,x", "--set", "units=english", "-"}, kTwoLines);
  ASSERT_EQ(b.rc, 0) << b.err;
  EXPECT_EQ(lines(b.out)[0], "scenario,x");

  const RunResult t = run_traj({"table", "--every", "10", "--to", "30", "--columns", "t,x", "--set",
                                "launch.speed=20", "--set", "launch.angle=30"});
  ASSERT_EQ(t.rc, 0) << t.err;
  const auto tl = lines(t.out);
  ASSERT_EQ(tl.size(), 4u);
  EXPECT_EQ(tl[0], "t,x");
  const double t10 = 10.0 / book::table_6_1::vx(20, 30 * kDeg);
  EXPECT_NEAR(csv_value(tl[0], tl[1], "t"), t10, kRel * t10);
}

TEST(Pipes, ColumnsErrors) {
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  const Case cases[] = {
      {{"run", "--columns", "t,bogus", "--set", "launch.speed=20"},
       "--columns: \"bogus\": unknown column; available: t,x,y,z,vx,vy,vz,speed"},
      {{"run", "--columns", "t,cd", "--set", "launch.speed=20"}, "\"cd\": not in this output (it needs drag"},
      {{"run", "--columns", "t,t", "--set", "launch.speed=20"}, "\"t\" is listed twice"},
      {{"run", "--columns", "t,,x", "--set", "launch.speed=20"}, "an empty column name"},
      {{"run", "--columns", "scenario", "--set", "launch.speed=20"}, "\"scenario\": not in this output"},
      {{"table", "--every", "10", "--columns", "x,spin_drift", "--set", "launch.speed=20"},
       "\"spin_drift\": not in this table (it needs body.twist and drag); available: range,x,t,y"},
      {{"table", "--every", "10", "--columns", "x,yy", "--set", "launch.speed=20"}, "\"yy\": unknown column"},
  };
  for (const Case& c : cases) {
    const RunResult r = run_traj(c.args);
    EXPECT_EQ(r.rc, 2) << c.message << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_TRUE(has(r.err, c.message)) << r.err;
  }
}

TEST(Pipes, HeaderUnitsFollowTheUnitSystem) {
  const RunResult si = run_traj({"run", "--header-units", "--set", "launch.speed=20"});
  ASSERT_EQ(si.rc, 0) << si.err;
  EXPECT_EQ(lines(si.out)[0], "t[s],x[m],y[m],z[m],vx[m/s],vy[m/s],vz[m/s],speed[m/s]");
  const RunResult en = run_traj({"run", "--header-units", "--columns", "t,x,speed", "--set", "units=english",
                                 "--set", "launch.speed=60"});
  ASSERT_EQ(en.rc, 0) << en.err;
  EXPECT_EQ(lines(en.out)[0], "t[s],x[ft],speed[ft/s]");
  // A drag scenario: dimensionless columns without brackets.
  const RunResult drag = run_traj({"run", "--header-units", "--columns", "t,mach,cd", "--set", "launch.speed=20",
                                   "--set", "drag.cd=0.3", "--set", "body.mass=1", "--set", "body.diameter=0.1"});
  ASSERT_EQ(drag.rc, 0) << drag.err;
  EXPECT_EQ(lines(drag.out)[0], "t[s],mach,cd");

  const RunResult sum = run_traj({"summary", "--format", "csv", "--header-units", "--set", "units=english", "--set",
                                  "launch.speed=60"});
  ASSERT_EQ(sum.rc, 0) << sum.err;
  const std::string h = lines(sum.out)[0];
  EXPECT_TRUE(h.rfind("name,status,solver,units,case,time_of_flight[s],range[ft],", 0) == 0) << h;
  EXPECT_TRUE(has(h, ",impact_speed[ft/s],")) << h;
  EXPECT_TRUE(has(h, ",steps,")) << h;

  const RunResult sw = run_traj({"sweep", "--header-units", "--vary", "launch.speed=10,20", "--vary",
                                 "launch.angle=30", "--set", "units=english", "--set", "launch.speed=10"});
  ASSERT_EQ(sw.rc, 0) << sw.err;
  EXPECT_TRUE(lines(sw.out)[0].rfind("launch.speed[ft/s],launch.angle[deg],name,", 0) == 0) << sw.out;

  const RunResult t = run_traj({"table", "--header-units", "--every", "10 yd", "--to", "20 yd", "--set",
                                "units=english", "--set", "launch.speed=300", "--set", "launch.angle=5"});
  ASSERT_EQ(t.rc, 0) << t.err;
  EXPECT_TRUE(lines(t.out)[0].rfind("range[yd],x[yd],t[s],y[ft],z[ft],speed[ft/s],mach,drop[in],drop_moa[MOA],", 0) == 0)
      << t.out;
}

TEST(Pipes, HeaderUnitsErrors) {
  const RunResult json = run_traj({"run", "--header-units", "--format", "json", "--set", "launch.speed=20"});
  EXPECT_EQ(json.rc, 2);
  EXPECT_TRUE(has(json.err, "--header-units: only with --format csv")) << json.err;
  EXPECT_TRUE(json.out.empty());
  const RunResult mixed = run_traj({"run", "--header-units", "-"}, kTwoLines);
  EXPECT_EQ(mixed.rc, 2);
  EXPECT_TRUE(has(mixed.err, "--header-units: the scenarios mix SI and English units")) << mixed.err;
  EXPECT_TRUE(mixed.out.empty());
  // summary streams: the header names the first summary's system, the other rows are counted (exit 4).
  const RunResult sum = run_traj({"summary", "--format", "csv", "--header-units", "-"}, kTwoLines);
  EXPECT_EQ(sum.rc, 4);
  EXPECT_EQ(lines(sum.out).size(), 3u);
  EXPECT_TRUE(has(sum.err, "1 summaries are not in the header's si units")) << sum.err;
}

TEST(Pipes, PrettyIsIndentedAndParsesToTheSame) {
  const std::vector<std::string> base{"run", "--format", "json", "--set", "launch.speed=20", "--interval", "0.5"};
  std::vector<std::string> pretty = base;
  pretty.push_back("--pretty");
  const RunResult a = run_traj(base), b = run_traj(pretty);
  ASSERT_EQ(a.rc, 0);
  ASSERT_EQ(b.rc, 0) << b.err;
  EXPECT_EQ(lines(a.out).size(), 1u);
  EXPECT_GT(lines(b.out).size(), 20u);
  EXPECT_TRUE(has(b.out, "\n  \"summary\": {\n    \"name\": ")) << b.out.substr(0, 80);
  EXPECT_EQ(nlohmann::json::parse(a.out), nlohmann::json::parse(b.out));
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"summary", "--pretty", "--set", "launch.speed=20"},
        {"sweep", "--pretty", "--format", "json", "--vary", "launch.angle=30", "--set", "launch.speed=20"},
        {"aim", "--pretty", "--target", "30", "--set", "launch.speed=20"},
        {"terminal", "--pretty", "--format", "json", "--mass", "1", "--cd", "0.5", "--area", "0.01"},
        {"table", "--pretty", "--format", "json", "--every", "10", "--to", "20", "--set", "launch.speed=20", "--set",
         "launch.angle=30"},
        {"montecarlo", "--pretty", "--samples", "3", "--vary-normal", "launch.speed=20,1", "--set",
         "launch.speed=20"}}) {
    const RunResult r = run_traj(args);
    EXPECT_EQ(r.rc, 0) << args[0] << ": " << r.err;
    EXPECT_TRUE(has(r.out, "{\n  \"")) << args[0] << ": " << r.out.substr(0, 80);
    EXPECT_TRUE(nlohmann::json::accept(r.out)) << args[0];
  }
}

TEST(Pipes, OutputFileAndDevFull) {
  char dir_template[] = "/tmp/traj_pipes_XXXXXX";
  const std::string dir = mkdtemp(dir_template);
  const std::string file = dir + "/run.csv";
  const RunResult r = run_traj({"run", "--columns", "t,x", "--header-units", "-o", file}, kTwoLines.substr(0, 46));
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(lines(slurp(file))[0], "t[s],x[m]");
  std::remove(file.c_str());
  rmdir(dir.c_str());
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", "--columns", "t,x", "--set", "units=english", "-o", "/dev/full", "-"},
        {"run", "--format", "json", "--pretty", "-o", "/dev/full"},
        {"summary", "--format", "csv", "--header-units", "-o", "/dev/full"}}) {
    const RunResult f = run_traj(args, kTwoLines);
    EXPECT_EQ(f.rc, 3) << args[0] << ": " << f.err;
    EXPECT_EQ(lines(f.err).size(), 1u) << f.err;
    EXPECT_TRUE(has(f.err, "/dev/full: write error")) << f.err;
  }
}

}  // namespace
}  // namespace traj::test
