// The table of scenario keys (traj/io/scenario_keys.hpp) against the code that
// reads and sets the values: the --set/--vary scalar paths and dimensions,
// and the words (model names) the derivation accepts. The parser's key lists
// are the table itself; the bad-input corpus checks their messages.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "scenario_values.hpp"
#include "traj/io/error.hpp"
#include "traj/io/scenario.hpp"
#include "traj/io/scenario_keys.hpp"
#include "traj/io/tables.hpp"

namespace traj::io {
namespace {

bool is_quantity(const ScenarioKey& k) { return k.kind == KeyKind::quantity || k.kind == KeyKind::quantity_or_word; }

TEST(ScenarioKeys, EveryScalarPathIsAQuantityOfTheTable) {
  const auto paths = detail::scalar_value_paths();
  ASSERT_GT(paths.size(), 50u);
  for (std::string_view p : paths) {
    const ScenarioKey* k = find_scenario_key(p);
    ASSERT_NE(k, nullptr) << p;
    EXPECT_TRUE(is_quantity(*k)) << p;
  }
}

TEST(ScenarioKeys, EveryQuantityPathHasTheTablesDimension) {
  // Including the array members (wind.layers.0.altitude, recovery.0.deploy.delay) path_dimension knows apart.
  int n = 0;
  for (const std::string& p : scenario_key_paths()) {
    const ScenarioKey* k = find_scenario_key(p);
    ASSERT_NE(k, nullptr) << p;
    if (!is_quantity(*k)) continue;
    const auto d = detail::path_dimension(p);
    ASSERT_TRUE(d.has_value()) << p;
    EXPECT_EQ(*d, k->dim) << p;
    ++n;
  }
  EXPECT_GT(n, 75);
}

TEST(ScenarioKeys, PathsAreUniqueAndFound) {
  std::set<std::string> seen;
  for (const std::string& p : scenario_key_paths()) EXPECT_TRUE(seen.insert(p).second) << p;
  EXPECT_NE(find_scenario_key("wind.layers.N.altitude"), nullptr);
  EXPECT_NE(find_scenario_key("rocket.stages.12.dry_mass"), nullptr);
  EXPECT_EQ(find_scenario_key("rocket.stages.dry_mass"), nullptr);
  EXPECT_EQ(find_scenario_key("launch.sped"), nullptr);
  EXPECT_EQ(find_scenario_key("launch.speed.x"), nullptr);
}

TEST(ScenarioKeys, ObjectNamesFollowTheKeys) {
  for (const ScenarioObject& o : scenario_objects()) {
    ASSERT_EQ(o.names.size(), o.keys.size()) << o.path;
    for (std::size_t i = 0; i < o.keys.size(); ++i) EXPECT_EQ(o.names[i], o.keys[i].name) << o.path;
    EXPECT_EQ(&scenario_object(o.id), &o) << o.path;
  }
}

// A scenario in which `path` takes a word; "@" stands for the JSON value.
struct WordCase {
  std::string_view path;
  std::string doc;
};

std::string with(std::string doc, const std::string& value) { return doc.replace(doc.find('@'), 1, value); }

// Concatenation by append (GCC 12's -Wrestrict misfires on "literal" + std::string).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts) out.append(p);
  return out;
}

TEST(ScenarioKeys, TheDerivationAcceptsEveryWordOfTheTableAndNoOther) {
  const std::string spin = R"({"body": {"mass": 0.145, "diameter": 0.074, "length": 0.1}, "drag": {"cd": 0.3},
                               "launch": {"speed": 40, "angle": 20}, "spin": {"rate": 200, "model": @, "cl": 0.2}})";
  const std::string rocket = R"({"body": {"mass": 0.05, "diameter": 0.025}, "drag": {"cd": 0.5},
      "rocket": {"propellant_mass": 0.01, "burn_rate": 0.01, "exhaust_velocity": 800, "delay": 2},
      "recovery": [{"cd": 1.5, "diameter": 0.3, "deploy": @}]})";
  const WordCase cases[] = {
      {"units", R"({"units": @, "launch": {"speed": 10, "angle": 45}})"},
      {"body.twist_direction", R"({"body": {"mass": 0.01, "diameter": 0.00782, "length": 0.03, "twist": "1:10 in",
          "twist_direction": @}, "drag": {"model": "G7", "bc": 0.3}, "launch": {"speed": 800, "angle": 1}})"},
      {"drag.model", R"({"body": {"mass": 0.01, "diameter": 0.00782}, "drag": {"model": @, "bc": 0.3},
          "launch": {"speed": 800, "angle": 1}})"},
      {"atmosphere.model", R"({"body": {"mass": 1, "diameter": 0.1}, "drag": {"cd": 0.5}, "atmosphere": {"model": @},
          "launch": {"speed": 50, "angle": 45}})"},
      {"solver.method", R"({"launch": {"speed": 10, "angle": 45}, "solver": {"method": @}})"},
  };
  for (const WordCase& c : cases) {
    const ScenarioKey* k = find_scenario_key(c.path);
    ASSERT_NE(k, nullptr) << c.path;
    ASSERT_FALSE(k->words.empty()) << c.path;
    for (std::string_view w : k->words) {
      EXPECT_NO_THROW(parse_scenarios(with(c.doc, cat({"\"", w, "\""})), {"t.json", ""}, {}))
          << c.path << " " << w;
    }
    EXPECT_THROW(parse_scenarios(with(c.doc, "\"no_such_word\""), {"t.json", ""}, {}), InputError) << c.path;
  }
  for (std::string_view w : find_scenario_key("spin.model")->words) {
    std::string doc = with(spin, cat({"\"", w, "\""}));
    if (w != "cl") doc.replace(doc.find(", \"cl\": 0.2"), 11, "");
    EXPECT_NO_THROW(parse_scenarios(doc, {"t.json", ""}, {})) << w;
  }
  EXPECT_THROW(parse_scenarios(with(spin, "\"kutta\""), {"t.json", ""}, {}), InputError);
  for (std::string_view w : find_scenario_key("recovery.0.deploy")->words) {
    EXPECT_NO_THROW(parse_scenarios(with(rocket, cat({"\"", w, "\""})), {"t.json", ""}, {})) << w;
    EXPECT_NO_THROW(parse_scenarios(with(rocket, cat({"{\"event\": \"", w, "\"}"})), {"t.json", ""}, {})) << w;
  }
  EXPECT_THROW(parse_scenarios(with(rocket, "\"burnout\""), {"t.json", ""}, {}), InputError);
  // The launch cases, each with heights that give it.
  const std::pair<std::string_view, std::string> launch_cases[] = {
      {"same_level", R"({"launch": {"speed": 10, "angle": 45}})"},
      {"target_higher", R"({"launch": {"speed": 30, "angle": 45}, "target": {"height": 5}})"},
      {"target_lower", R"({"launch": {"speed": 10, "angle": 45, "height": 5}})"},
      {"dropped", R"({"launch": {"speed": 10, "angle": 0, "height": 5}})"},
  };
  const ScenarioKey* kc = find_scenario_key("case");
  ASSERT_EQ(kc->words.size(), std::size(launch_cases));
  for (std::size_t i = 0; i < kc->words.size(); ++i) {
    EXPECT_EQ(kc->words[i], launch_cases[i].first);
    const std::string doc = cat({"{\"case\": \"", launch_cases[i].first, "\", ", std::string_view(launch_cases[i].second).substr(1)});
    EXPECT_NO_THROW(parse_scenarios(doc, {"t.json", ""}, {})) << doc;
  }
}

TEST(ScenarioKeys, DragModelsAreTheStandardDragFunctions) {
  const ScenarioKey* k = find_scenario_key("drag.model");
  ASSERT_NE(k, nullptr);
  EXPECT_TRUE(k->any_case);
  const auto names = standard_drag_function_names();
  ASSERT_EQ(k->words.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(k->words[i], names[i]);
}

}  // namespace
}  // namespace traj::io
