#pragma once
// The derivation's parts (scenario_derive.cpp, scenario_spin.cpp,
// scenario_rocket.cpp) and the checks they share. Private to traj_io.
#include <string>
#include <string_view>

#include "scenario_values.hpp"
#include "traj/problem.hpp"

namespace traj::io::detail {

// Path-aware checks on derived values; messages in the scenario's units
// ("launch.speed: must be >= 0, got -3 m/s"), paths prefixed for a batch.
struct Checker {
  std::string prefix;
  UnitSystem units = UnitSystem::si;

  [[noreturn]] void fail(std::string_view path, std::string_view what) const;
  // fail(), for a file the key names that could not be read when `unreadable` (exit 3).
  [[noreturn]] void fail_file(std::string_view path, std::string_view what, bool unreadable) const;
  std::string show(double si, Dim d) const;
  void positive(std::string_view path, double si, Dim d) const;
  void non_negative(std::string_view path, double si, Dim d) const;
  double required(std::string_view path, const OptD& v) const;  // "path: required" when absent
};

// After body and drag: p.spin (the models need the body's size).
void derive_spin(const Checker& c, const SpinValues& s, Problem& p);
// After body, launch and target: p.rocket, and p.body.mass becomes the
// launch mass (dry airframe + propellant, or + the motor's loaded mass).
void derive_rocket(const Checker& c, const ScenarioValues& v, Problem& p);
// After body: p.mass_rate.
void derive_mass_rate(const Checker& c, const ScenarioValues& v, Problem& p);

// After rocket: rocket.delay (the ejection) and p.recovery; warnings into s.
void derive_recovery(const Checker& c, const ScenarioValues& v, Scenario& s);

// A warning in s.warnings for each value far outside its field's plausible
// range (plausible.cpp).
void note_implausible(const Checker& c, Scenario& s);

}  // namespace traj::io::detail
