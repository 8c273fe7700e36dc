// io::Varier: the direct parameter setters give the same problem as
// re-parsing the scenario with the value as a --set override.
#include <gtest/gtest.h>

#include <cmath>

#include "traj/io/error.hpp"
#include "traj/io/parameters.hpp"

namespace traj::io {
namespace {

constexpr double kSame = 1e-15;  // relative: same arithmetic, same result

const char* kGolf =
    R"({"name":"golf","body":{"mass":0.0459,"diameter":0.0427},"drag":{"cd":0.25},"launch":{"speed":70,"angle":12},"wind":[0,0,3]})";

Scenario reparsed(const std::string& text, const std::vector<std::pair<std::string, std::string>>& sets) {
  std::vector<Override> o;
  for (const auto& [k, v] : sets) o.push_back(Override{k, v});
  return parse_scenarios(text, SourceInfo{"x.json", ""}, o).at(0);
}

void expect_same(const Problem& a, const Problem& b) {
  EXPECT_TRUE(a.launch.velocity.isApprox(b.launch.velocity, kSame)) << a.launch.velocity.transpose();
  EXPECT_TRUE(a.launch.position.isApprox(b.launch.position, kSame) || a.launch.position == b.launch.position);
  EXPECT_EQ(a.wind.velocity, b.wind.velocity);
  EXPECT_EQ(a.body.mass, b.body.mass);
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.target.height, b.target.height);
}

TEST(VarierTest, DirectSettersMatchReparse) {
  const std::vector<std::string> paths{"launch.angle", "launch.speed", "wind.2", "body.mass", "gravity"};
  const Varier v(kGolf, SourceInfo{"x.json", ""}, {}, paths);
  for (std::size_t i = 0; i < paths.size(); ++i) EXPECT_TRUE(v.direct(i)) << paths[i];
  Scenario s;
  v.apply({30, 55, -2, 0.05, 9.81}, s);
  const Scenario r = reparsed(kGolf, {{"launch.angle", "30"}, {"launch.speed", "55"}, {"wind.2", "-2"},
                                      {"body.mass", "0.05"}, {"gravity", "9.81"}});
  expect_same(s.problem, r.problem);
  EXPECT_EQ(s.name, "golf");
}

TEST(VarierTest, StageValuesAreDirectAndMatchReparse) {
  const std::string text =
      R"({"body":{"mass":2},"rocket":{"stages":[{"propellant_mass":4,"burn_rate":1,"exhaust_velocity":1500,"dry_mass":1},)"
      R"({"propellant_mass":1,"burn_rate":0.5,"isp":200}]}})";
  const std::vector<std::string> paths{"rocket.stages.0.dry_mass", "rocket.stages.1.ignition_delay",
                                       "rocket.stages.1.propellant_mass", "rocket.stages.2.dry_mass"};
  const Varier v(text, SourceInfo{"x.json", ""}, {}, {paths[0], paths[1], paths[2]});
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(v.direct(i)) << paths[i];
  Scenario s;
  v.apply({1.5, 0.75, 1.25}, s);
  const Scenario r =
      reparsed(text, {{paths[0], "1.5"}, {paths[1], "0.75"}, {paths[2], "1.25"}});
  expect_same(s.problem, r.problem);
  EXPECT_EQ(s.problem.body.mass, 2 + 1.5 + 4 + 1.25);  // the part above + each stage's dry mass and propellant
  EXPECT_EQ(s.problem.rocket->stages[1].ignition_delay, 0.75);
  EXPECT_EQ(s.problem.rocket->stages[0].dropped_mass, r.problem.rocket->stages[0].dropped_mass);
  // A stage the scenario does not have is a stage without a motor at every point: refused once.
  try {
    const Varier past(text, SourceInfo{"x.json", ""}, {}, {paths[3]});
    ADD_FAILURE() << "a third stage without a motor was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--vary rocket.stages.2.dry_mass: rocket.stages.2.dry_mass cannot be varied in x.json: rocket.stages[2]: "
              "give motor (a thrust curve file) or a constant burn (burn_rate, exhaust_velocity or isp, and "
              "propellant_mass or burn_time)");
  }
}

TEST(VarierTest, EnglishUnitsAreConverted) {
  const std::string text = R"({"units":"english","launch":{"speed":100,"angle":10,"height":5}})";
  const Varier v(text, SourceInfo{"x.json", ""}, {}, {"launch.height", "launch.speed"});
  Scenario s;
  v.apply({20, 150}, s);
  expect_same(s.problem, reparsed(text, {{"launch.height", "20"}, {"launch.speed", "150"}}).problem);
  EXPECT_EQ(s.launch_case, LaunchCase::target_lower);
}

TEST(VarierTest, DerivedFieldsFollowAVariedValue) {
  const std::string weight = R"({"body":{"weight":1,"diameter":0.1},"drag":{"cd":0.3},"launch":{"speed":10}})";
  const Varier v(weight, SourceInfo{"x.json", ""}, {}, {"gravity", "atmosphere.density", "solver.max_steps"});
  EXPECT_TRUE(v.direct(0));   // mass = weight / g is derived again from the varied gravity
  EXPECT_TRUE(v.direct(1));
  EXPECT_FALSE(v.direct(2));  // a whole number: --set's route
  Scenario s;
  v.apply({5.0, 1.0, 1000.0}, s);
  EXPECT_DOUBLE_EQ(s.problem.body.mass, 1.0 / 5.0);
  EXPECT_DOUBLE_EQ(s.problem.atmosphere.constant.density, 1.0);
  EXPECT_EQ(s.problem.solver.max_steps, 1000);
}

TEST(VarierTest, MistypedPathIsRefusedBeforeAnyPoint) {
  try {
    const Varier v(kGolf, SourceInfo{"x.json", ""}, {}, {"launch.sped"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--vary launch.sped: launch.sped cannot be varied in x.json: launch.sped: unknown key (did "
                           "you mean \"speed\"?)");
  }
}

TEST(VarierTest, InvalidValueGivesTheParserMessage) {
  const Varier v(kGolf, SourceInfo{"x.json", ""}, {}, {"launch.speed"});
  Scenario s;
  try {
    v.apply({-1.0}, s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "x.json: launch.speed: must be >= 0, got -1 m/s");
  }
}

// --vary's values: bare numbers as they are, units converted to the scenario's
// system (a value in the system's own unit exactly), the wrong dimension named.
TEST(VarierTest, ValuesWithUnits) {
  const Varier si(kGolf, SourceInfo{"x.json", ""}, {}, {"launch.speed", "launch.angle", "wind.2"});
  EXPECT_EQ(si.value(0, "50", "--vary"), 50.0);
  EXPECT_EQ(si.value(0, "50 mph", "--vary"), 50 * 0.44704);  // what --set launch.speed="50 mph" gives in SI
  EXPECT_EQ(si.value(1, "30 deg", "--vary"), 30.0);
  EXPECT_NEAR(si.value(1, "0.5 rad", "--vary"), 0.5 * 180 / M_PI, 1e-12);
  EXPECT_EQ(si.value(2, "-3 m/s", "--vary"), -3.0);
  try {
    si.value(0, "50 kg", "--vary launch.speed=50 kg");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--vary launch.speed=50 kg: unit \"kg\" is a mass, expected a speed (e.g. m/s)");
  }
  const std::string english = R"({"units":"english","launch":{"speed":100,"angle":10}})";
  const Varier en(english, SourceInfo{"x.json", ""}, {}, {"launch.speed"});
  EXPECT_EQ(en.value(0, "100", "--vary"), 100.0);
  EXPECT_NEAR(en.value(0, "30.48 m/s", "--vary"), 100.0, 1e-12);
  EXPECT_EQ(en.value(0, "100 ft/s", "--vary"), 100.0);
}

TEST(VarierTest, PathThatCannotApplyIsRefusedOnce) {
  // No wind in the scenario: --set wind.velocity.2=V makes "velocity" an object, which
  // no value can mend, so the path is refused before any point, naming the option.
  const std::string english = R"({"units":"english","launch":{"speed":100,"angle":10}})";
  try {
    const Varier v(english, SourceInfo{"x.json", ""}, {}, {"wind.velocity.2"}, {"--vary wind.velocity.2=1,2"});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--vary wind.velocity.2=1,2: wind.velocity.2 cannot be varied in x.json: wind.velocity: "
                           "expected an array of 3 numbers [x, y, z], got an object");
  }
}

}  // namespace
}  // namespace traj::io
