// One path from scenario to answer: a value varied by io::Varier (sweep,
// montecarlo, plot --vary) gives the same scenario and the same flight as
// `--set path=value` through the parser, for every shipped scenario and
// every path a sweep accepts for it: the numbers and strings the file holds
// and every scalar path the direct setters know. Invalid values must give
// the same message both ways. A rifle's zero is the rifle's (parameters.hpp):
// both routes fly a point with the base scenario's zero, unless the path
// moves the zero (scenario_zero.hpp, the one rule both take).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario_detail.hpp"
#include "scenario_values.hpp"
#include "scenario_zero.hpp"
#include "traj/io/error.hpp"
#include "traj/io/parameters.hpp"
#include "traj/io/scenario.hpp"
#include "traj/solve.hpp"

namespace traj::io {
namespace {

constexpr double kRelTol = 1e-12;  // relative, the issue's bound (the two routes should agree exactly)

using nlohmann::json;

std::string shortest(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Every leaf of the document as a dotted path (array elements by index, as --set writes them).
void leaves(const json& j, const std::string& at, std::vector<std::pair<std::string, const json*>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) leaves(*it, at.empty() ? it.key() : at + "." + it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) leaves(j[i], at + "." + std::to_string(i), out);
  } else if (!at.empty()) {
    out.emplace_back(at, &j);
  }
}

// A plausible value of each dimension for paths the file does not give.
double typical(Dim d) {
  switch (d) {
    case Dim::angle: return 25.0;
    case Dim::speed: return 30.0;
    case Dim::length: return 0.4;
    case Dim::mass: return 0.3;
    case Dim::time: return 3.0;
    case Dim::acceleration: return 9.7;
    case Dim::density: return 1.1;
    case Dim::area: return 0.01;
    case Dim::force: return 2.0;
    case Dim::mass_rate: return 0.02;
    case Dim::angular_rate: return 150.0;
    case Dim::temperature_delta: return 5.0;
    case Dim::temperature: return 20.0;
    case Dim::pressure: return 29.0;  // inHg in English scenarios, a near vacuum in SI ones
    case Dim::fraction: return 0.4;
    case Dim::areal_density: return 0.3;
    default: return 0.3;
  }
}

struct Outcome {
  std::string error;  // empty: the scenario is valid
  Scenario scenario;
  Summary summary;
};

Outcome fly(const std::function<Scenario()>& make) {
  Outcome o;
  try {
    o.scenario = make();
  } catch (const InputError& e) {
    o.error = e.what();
    return o;
  }
  o.summary = solve(o.scenario.problem, SolveOptions{}, nullptr);
  return o;
}

bool close(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b)) || std::fabs(a - b) <= kRelTol * std::max(std::fabs(a), std::fabs(b));
}

::testing::AssertionResult same(const Outcome& a, const Outcome& b) {
  if (a.error != b.error) return ::testing::AssertionFailure() << "vary: \"" << a.error << "\" set: \"" << b.error << "\"";
  if (!a.error.empty()) return ::testing::AssertionSuccess();
  const Summary &x = a.summary, &y = b.summary;
  if (x.status != y.status) return ::testing::AssertionFailure() << "status differs";
  if (x.impact.has_value() != y.impact.has_value() || x.apex.has_value() != y.apex.has_value()) {
    return ::testing::AssertionFailure() << "impact or apex present in one only";
  }
  const EventPoint none;  // stands in for an absent apex on both sides
  const EventPoint &xa = x.apex.value_or(none), &ya = y.apex.value_or(none);
  const double fx[] = {x.final_state.t, x.range.value_or(0.0), xa.t, x.max_speed, a.scenario.problem.body.mass,
                       a.scenario.problem.body.area, default_interval(a.scenario)};
  const double fy[] = {y.final_state.t, y.range.value_or(0.0), ya.t, y.max_speed, b.scenario.problem.body.mass,
                       b.scenario.problem.body.area, default_interval(b.scenario)};
  for (std::size_t i = 0; i < std::size(fx); ++i)
    if (!close(fx[i], fy[i])) return ::testing::AssertionFailure() << "field " << i << ": " << fx[i] << " vs " << fy[i];
  for (int i = 0; i < x.final_state.x.size(); ++i) {
    if (!close(x.final_state.x[i], y.final_state.x[i]) || !close(xa.x[i], ya.x[i])) {
      return ::testing::AssertionFailure() << "state component " << i << ": " << x.final_state.x[i] << " vs "
                                           << y.final_state.x[i];
    }
  }
  if (a.scenario.launch_case != b.scenario.launch_case || a.scenario.interval != b.scenario.interval ||
      a.scenario.problem.solver.force_numeric != b.scenario.problem.solver.force_numeric) {
    return ::testing::AssertionFailure() << "scenario fields differ";
  }
  return ::testing::AssertionSuccess();
}

// --set's route: the overrides on the JSON document, parsed again, and the
// point zeroed by the rule a varied point follows (`nominal`: the base
// scenario's solved zero; `path`: the varied path).
Scenario set_route(const std::string& text, const SourceInfo& src, const std::vector<Override>& overrides,
                   std::optional<double> nominal, const std::string& path) {
  detail::json d = detail::parse_document(text, src.name);
  try {
    for (const Override& o : overrides) detail::apply_scenario_override(d, o);
    Scenario s = detail::build_scenario(d, "", src, 0, false);
    detail::zero_point(s, nominal, detail::moves_zero(path));
    return s;
  } catch (const InputError& e) {
    throw InputError(src.name + ": " + e.what());
  }
}

// The base scenario's zero (the bore's angle above the line of sight) when it has one: solved once.
std::optional<double> nominal_zero(const std::string& text, const SourceInfo& src, const std::vector<Override>& cap) {
  detail::json d = detail::parse_document(text, src.name);
  for (const Override& o : cap) detail::apply_scenario_override(d, o);
  Scenario s = detail::build_scenario(d, "", src, 0, false);
  if (!s.values->launch.zero) return std::nullopt;
  return detail::solve_zero(s);
}

std::string read(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(DeriveEquivalenceTest, EveryShippedScenarioEveryPath) {
  const std::filesystem::path dir = std::filesystem::path(TRAJ_SOURCE_DIR) / "scenarios";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 30u);
  std::size_t compared = 0, direct = 0, invalid = 0, refused_paths = 0;
  for (const auto& file : files) {
    const json doc = json::parse(read(file));
    std::vector<json> objects = doc.is_array() ? std::vector<json>(doc.begin(), doc.end()) : std::vector<json>{doc};
    for (const json& object : objects) {
      const std::string text = object.dump();
      const SourceInfo src{file.filename().string(), dir.string()};
      // Both routes get the same step cap, so a varied value that makes the flight stiff
      // (a spinning rocket, a huge viscosity) ends in bounded time.
      const std::vector<Override> cap{Override{"solver.max_steps", "20000"}};
      const Varier base(text, src, cap, {});
      const std::optional<double> nominal = nominal_zero(text, src, cap);
      std::vector<std::pair<std::string, const json*>> found;
      leaves(object, "", found);
      std::vector<std::pair<std::string, std::vector<double>>> cases;
      std::set<std::string> seen;
      for (const auto& [path, leaf] : found) {
        seen.insert(path);
        const double x = leaf->is_number() ? leaf->get<double>() : 1.5;
        cases.push_back({path, {x * 1.1 + 0.1, x * 0.5, -x - 1.0}});
      }
      for (std::string_view p : detail::scalar_value_paths()) {
        if (seen.count(std::string(p))) continue;
        const auto setter = detail::value_setter(*base.base().values, p);
        ASSERT_TRUE(setter.has_value()) << p;
        const double t = typical(setter->dim);
        cases.push_back({std::string(p), {t, 2.0 * t}});
      }
      for (const auto& [path, values] : cases) {
        if (path == "solver.max_steps") continue;  // the cap itself
        // A path that cannot apply to this scenario (a key that takes no number, such as a
        // name or a word) is refused once, when the Varier is made: then --set's route
        // must fail at every value too.
        std::optional<Varier> made;
        std::string refused;
        try {
          made.emplace(text, src, cap, std::vector<std::string>{path});
        } catch (const InputError& e) {
          refused = e.what();
        }
        if (!made) {
          for (double value : values) {
            SCOPED_TRACE(file.filename().string() + " " + path + "=" + shortest(value) + ": " + refused);
            const Outcome b = fly([&] {
              return set_route(text, src, {cap[0], Override{path, shortest(value)}}, nominal, path);
            });
            EXPECT_FALSE(b.error.empty());
            ++refused_paths;
          }
          continue;
        }
        const Varier& v = *made;
        direct += v.direct(0) ? 1 : 0;
        for (double value : values) {
          SCOPED_TRACE(file.filename().string() + " " + path + "=" + shortest(value));
          const Outcome a = fly([&] {
            Scenario s;
            v.apply({value}, s);
            return s;
          });
          const Outcome b = fly([&] {
            return set_route(text, src, {cap[0], Override{path, shortest(value)}}, nominal, path);
          });
          EXPECT_TRUE(same(a, b));
          ++compared;
          invalid += a.error.empty() ? 0 : 1;
        }
      }
    }
  }
  // The suite must really exercise both outcomes and the direct setters.
  EXPECT_GT(compared, 2000u);
  EXPECT_GT(direct, 1000u);
  EXPECT_GT(invalid, 200u);
  // Keys that need a companion (earth.latitude and earth.azimuth, body.twist and
  // body.length) are invalid alone, so most scenarios reject them: at most 3/5.
  EXPECT_LT(invalid, compared * 3 / 5);
  std::printf("compared %zu points (%zu direct paths), %zu invalid, %zu values of paths refused up front\n", compared,
              direct, invalid, refused_paths);
}

}  // namespace
}  // namespace traj::io

namespace traj::io {
namespace {

std::vector<std::string> warnings_of(const std::string& text) {
  return parse_scenarios(text, SourceInfo{"w.json", ""}, {}).at(0).warnings;
}

TEST(DeriveTest, SettingsThatCannotActWarn) {
  const auto w = warnings_of(R"({"launch":{"speed":10},"wind":[3,0,0],"atmosphere":{"density":1.0}})");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], "wind: has no effect without drag or spin (nothing in the scenario feels the air)");
  EXPECT_EQ(w[1], "atmosphere: has no effect without drag or spin");
  const auto f = warnings_of(R"({"launch":{"speed":10},"solver":{"method":"rk4","rtol":1e-6}})");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0], "solver.rtol: only used by the adaptive methods (dopri5, dop853)");
  // With drag the same wind acts: no warning.
  EXPECT_TRUE(warnings_of(R"({"launch":{"speed":10},"body":{"mass":1,"diameter":0.1},"drag":{"cd":0.5},"wind":[3,0,0]})")
                  .empty());
}

}  // namespace
}  // namespace traj::io
