// The C interface (traj.h): traj_summary and traj_run print what the CLI prints, for
// every shipped scenario; errors come back as the CLI's one line, never an abort;
// traj_solve matches the closed form without air and the JSON path with it, keeps the
// final point in the last slot of a short buffer, and gives equal answers from 8
// threads at once.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "run_traj.hpp"
#include "traj.h"

namespace {

using traj::test::field;
using traj::test::run_traj;
using traj::test::source_path;

constexpr double kClosedFormTol = 1e-12;  // relative: the closed form against the book's Table 6-1

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The C call's text, or its error as "error: ..." (both freed).
std::string summary_of(const std::string& json) {
  char* error = nullptr;
  char* out = traj_summary(json.c_str(), &error);
  std::string r = out != nullptr ? std::string(out) : "error: " + std::string(error != nullptr ? error : "(none)");
  traj_free(out);
  traj_free(error);
  return r;
}

// The C interface reads scenarios as text, so their relative file names resolve against
// the current directory: each comparison runs from scenarios/, as the CLI's from its file.
struct InScenarios {
  std::filesystem::path was = std::filesystem::current_path();
  InScenarios() { std::filesystem::current_path(source_path("scenarios")); }
  ~InScenarios() { std::filesystem::current_path(was); }
};

// A 45 g ball at 40 m/s with drag and backspin: the integrator, not the closed form.
traj_shot ball() {
  traj_shot s{};
  s.position[1] = 1.0;
  s.velocity[0] = 40.0 * std::cos(0.3);
  s.velocity[1] = 40.0 * std::sin(0.3);
  s.mass = 0.045;
  s.area = 0.00143;
  s.cd = 0.25;
  s.spin[2] = 300.0;
  s.cl = 0.15;
  s.air_density = 1.225;
  s.wind[2] = 2.0;
  s.gravity = 9.80665;
  s.max_time = 30.0;
  return s;
}

// traj_summary_file's text, or its error as "error: ..." (both freed).
std::string summary_of_file(const std::string& path) {
  char* error = nullptr;
  char* out = traj_summary_file(path.c_str(), &error);
  std::string r = out != nullptr ? std::string(out) : "error: " + std::string(error != nullptr ? error : "(none)");
  traj_free(out);
  traj_free(error);
  return r;
}

TEST(CApi, SummaryEqualsTheCliForEveryShippedScenario) {
  int compared = 0;
  for (const auto& e : std::filesystem::directory_iterator(source_path("scenarios"))) {
    if (e.path().extension() != ".json") continue;
    const std::string path = e.path().string();
    const auto cli = run_traj({"summary", path});
    ASSERT_EQ(cli.rc, 0) << path << ": " << cli.err;
    EXPECT_EQ(summary_of_file(path), cli.out) << path;  // byte for byte
    {
      InScenarios here;  // the text form resolves the scenario's file names from here
      EXPECT_EQ(summary_of(read(path)), cli.out) << path;
    }
    ++compared;
  }
  EXPECT_GE(compared, 40);
}

TEST(CApi, AnUnreadableFileIsAnError) {
  const std::string r = summary_of_file(source_path("scenarios/no_such_scenario.json"));
  EXPECT_EQ(r.rfind("error: ", 0), 0u) << r;
  EXPECT_NE(r.find("no_such_scenario.json"), std::string::npos) << r;
}

TEST(CApi, RunEqualsTheCliJson) {
  InScenarios here;
  for (const std::string name : {"same_level_si.json", "fig6-10_cannon.json", "golf_slice.json"}) {
    const auto cli = run_traj({"run", name, "--format", "json", "--interval", "0.25"});
    ASSERT_EQ(cli.rc, 0) << cli.err;
    char* error = nullptr;
    char* out = traj_run(read(name).c_str(), 0.25, &error);
    ASSERT_NE(out, nullptr) << error;
    EXPECT_EQ(error, nullptr);
    EXPECT_EQ(std::string(out), cli.out) << name;
    traj_free(out);
    out = traj_run_file(name.c_str(), 0.25, &error);
    ASSERT_NE(out, nullptr) << error;
    EXPECT_EQ(std::string(out), cli.out) << name;
    traj_free(out);
  }
}

TEST(CApi, ABadScenarioIsTheCliMessage) {
  const std::string bad = R"({"launch": {"speed": -5, "angle": 45}})";
  const auto cli = run_traj({"summary", "-"}, bad);
  ASSERT_EQ(cli.rc, 2) << cli.out;
  const std::string c = summary_of(bad);
  ASSERT_EQ(c.rfind("error: ", 0), 0u) << c;
  const std::string message = c.substr(7);
  EXPECT_NE(message.find("launch.speed"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  // The CLI names its source "-:1", the C interface "scenario": the rest is the same line.
  EXPECT_EQ(message.rfind("scenario: ", 0), 0u) << message;
  const std::string tail = message.substr(message.find(':'));
  EXPECT_NE(cli.err.find(tail), std::string::npos) << cli.err << " vs " << message;
}

TEST(CApi, MalformedAndNullInputFailWithAMessage) {
  EXPECT_NE(summary_of("{\"launch\": ").find("error: scenario"), std::string::npos);
  char* error = nullptr;
  EXPECT_EQ(traj_summary(nullptr, &error), nullptr);
  ASSERT_NE(error, nullptr);
  EXPECT_NE(std::string(error).find("NULL"), std::string::npos);
  traj_free(error);
  EXPECT_EQ(traj_run("{}", std::nan(""), &error), nullptr);
  ASSERT_NE(error, nullptr);
  EXPECT_NE(std::string(error).find("interval"), std::string::npos);
  traj_free(error);
  EXPECT_EQ(traj_summary("{\"launch\": 1}", nullptr), nullptr);  // no error pointer: still no abort
}

TEST(CApi, SolveWithoutAirIsTheBooksTable61) {
  const double v0 = 50.0, phi = std::numbers::pi / 4.0, g = 9.8;
  const double T = 2.0 * v0 * std::sin(phi) / g, R = v0 * T * std::cos(phi);
  traj_shot s{};
  s.velocity[0] = v0 * std::cos(phi);
  s.velocity[1] = v0 * std::sin(phi);
  s.mass = 1.0;
  s.gravity = g;
  s.max_time = 60.0;
  traj_result r{};
  const char* why = "unset";
  ASSERT_EQ(traj_solve(&s, 0.0, nullptr, 0, &r, &why), 0) << why;
  EXPECT_EQ(why, nullptr);
  EXPECT_EQ(r.status, TRAJ_STATUS_IMPACT);
  EXPECT_NEAR(r.range, R, kClosedFormTol * R);
  EXPECT_NEAR(r.time_of_flight, T, kClosedFormTol * T);
  EXPECT_NEAR(r.apex_height, v0 * v0 * std::sin(phi) * std::sin(phi) / (2.0 * g), kClosedFormTol * 100.0);
  EXPECT_EQ(r.sample_count, 0u);
}

TEST(CApi, SolveWithAirEqualsTheScenarioPath) {
  // The same ball as a scenario (SI, constant C_D and C_L) through traj_summary.
  const traj_shot s = ball();
  traj_result r{};
  ASSERT_EQ(traj_solve(&s, 0.0, nullptr, 0, &r, nullptr), 0);
  char angle[32];
  std::snprintf(angle, sizeof angle, "%.17g", 0.3 * 180.0 / std::numbers::pi);
  const std::string json = summary_of(R"({"units": "si", "gravity": 9.80665, "launch": {"speed": 40, "angle": )" +
                                      std::string(angle) +
                                      R"(, "height": 1}, "body": {"mass": 0.045, "area": 0.00143},
    "drag": {"cd": 0.25}, "spin": {"rate": 300, "axis": [0, 0, 1], "model": "cl", "cl": 0.15},
    "wind": {"velocity": [0, 0, 2]}, "atmosphere": {"density": 1.225}, "solver": {"max_time": 30}})");
  ASSERT_EQ(json.rfind("error", 0), std::string::npos) << json;
  constexpr double kPrinted = 1e-6;  // relative: the summary prints 7 significant digits
  EXPECT_NEAR(r.range, field(json, "range"), kPrinted * r.range);
  EXPECT_NEAR(r.time_of_flight, field(json, "time_of_flight"), kPrinted * r.time_of_flight);
  EXPECT_EQ(r.status, TRAJ_STATUS_IMPACT);
  EXPECT_GT(r.final_position[2], 0.0);  // the cross wind carries it along +z
}

TEST(CApi, SolveKeepsTheFinalPointInTheLastSlot) {
  const traj_shot s = ball();
  std::vector<traj_sample> buf(5);
  traj_result all{}, few{};
  std::vector<traj_sample> big(1000);
  ASSERT_EQ(traj_solve(&s, 0.1, big.data(), big.size(), &all, nullptr), 0);
  ASSERT_EQ(traj_solve(&s, 0.1, buf.data(), buf.size(), &few, nullptr), 0);
  ASSERT_GT(all.sample_count, 5u);
  EXPECT_EQ(all.samples_dropped, 0u);
  EXPECT_EQ(few.sample_count, 5u);
  EXPECT_EQ(few.samples_dropped, all.sample_count - 5u);
  EXPECT_EQ(buf[0].t, 0.0);
  EXPECT_NEAR(buf[1].t, 0.1, 1e-15);
  EXPECT_EQ(buf[4].t, all.time_of_flight);
  EXPECT_EQ(buf[4].position[0], big[all.sample_count - 1].position[0]);
  EXPECT_NEAR(buf[4].position[1], 0.0, 1e-9);  // on the ground plane (m)
}

TEST(CApi, SolveRefusesBadShotsWithAStaticMessage) {
  traj_shot s = ball();
  traj_result r{};
  const char* why = nullptr;
  s.mass = 0.0;
  EXPECT_NE(traj_solve(&s, 0.0, nullptr, 0, &r, &why), 0);
  EXPECT_STREQ(why, "traj_solve: mass must be > 0 (kg)");
  s = ball();
  s.velocity[0] = std::nan("");
  EXPECT_NE(traj_solve(&s, 0.0, nullptr, 0, &r, &why), 0);
  EXPECT_NE(std::string(why).find("finite"), std::string::npos);
  s = ball();
  s.air_density = 0.0;
  EXPECT_NE(traj_solve(&s, 0.0, nullptr, 0, &r, &why), 0);
  EXPECT_NE(std::string(why).find("air_density"), std::string::npos);
  EXPECT_NE(traj_solve(nullptr, 0.0, nullptr, 0, &r, &why), 0);
  EXPECT_NE(traj_solve(&s, 0.0, nullptr, 0, &r, nullptr), 0);  // no error pointer: still no abort
}

TEST(CApi, EightThreadsAtOnceGiveTheSingleThreadedAnswers) {
  InScenarios here;
  const std::vector<std::string> names = {"golf_slice.json", "rifle_308_g1.json", "model_rocket.json",
                                          "baseball_curveball.json", "same_level_english.json"};
  std::vector<std::string> texts, expected;
  for (const auto& n : names) {
    texts.push_back(read(n));
    expected.push_back(summary_of(texts.back()));
    ASSERT_EQ(expected.back().rfind("error", 0), std::string::npos) << expected.back();
  }
  const traj_shot shot = ball();
  traj_result want{};
  ASSERT_EQ(traj_solve(&shot, 0.0, nullptr, 0, &want, nullptr), 0);

  constexpr int kThreads = 8, kRounds = 6;
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < kRounds; ++k) {
        const std::size_t i = static_cast<std::size_t>(t + k) % texts.size();
        if (summary_of(texts[i]) != expected[i]) ++mismatches[t];
        traj_sample buf[64];
        traj_result r{};
        if (traj_solve(&shot, 0.05, buf, 64, &r, nullptr) != 0 || r.range != want.range ||
            r.time_of_flight != want.time_of_flight) {
          ++mismatches[t];
        }
        if (summary_of("{\"launch\": {\"speed\": -1}}").find("launch.speed") == std::string::npos) ++mismatches[t];
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

}  // namespace
