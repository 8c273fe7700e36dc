#pragma once
// The answers of traj aim and traj terminal as records (field tables in
// src/io/answers.cpp): the CLI gives them in SI, these print them in the
// scenario's (or --units') unit system.
#include <optional>
#include <string>
#include <string_view>

#include "traj/aim.hpp"
#include "traj/io/scenario.hpp"
#include "traj/result.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

// traj terminal: {"terminal_velocity":v,"unit":"ft/s","mph":...,"km_h":...}
// (v in the unit system's speed unit), or the CSV header and row of the same fields.
void append_terminal(std::string& out, double terminal_velocity, UnitSystem u, bool csv);

// traj aim: what was asked and what was found, one JSON line. Only the fields
// of the question asked are there:
//   --target: solve, target, status, message (unreachable), solutions, max_range (angle mode)
//   --zero:   solve "zero", zero, status, then the zero's figures or a message
//   the scenario's target plane: solve "target", target_distance, status, then the
//             figures (as the zero's) and the correction from the scenario's elevation
//   --max-range: status "max_range" and the flight, or "unreachable" and a message
// The distances asked for are echoed in the unit they were written in (zero_unit, target.unit).
struct AimAnswer {
  const Scenario& s;
  std::string_view solve = {};  // "angle", "speed", "zero", "target"; empty for --max-range
  std::string_view status = {};  // "hit", "unreachable", "max_range"
  std::string message = {};  // unreachable: why
  std::optional<GivenQuantity> zero = {};  // --zero's distance, as written
  std::optional<AimTarget> target = {};   // --target
  GivenQuantity target_unit = {};         // the unit --target is echoed in (si: unused)
  const ZeroSolution* zero_solution = nullptr;  // --zero or the target plane, found
  const MaxRange* max_range = nullptr;          // --max-range, found
  const AimResult* result = nullptr;            // --target
};
void append_aim_json(std::string& out, const AimAnswer& a);

// Why traj aim found no answer, one line in the scenario's units: --target (`by_speed`:
// --solve speed), or --zero `distance` (m) with the miss tolerance `miss_tol` (m).
std::string aim_unreachable_message(const Scenario& s, const AimTarget& t, const AimResult& r, bool by_speed);
std::string zero_unreachable_message(const Scenario& s, const ZeroSolution& z, double distance, double miss_tol);

}  // namespace io
}  // namespace traj
