#pragma once
// Hard limits that keep a run bounded whatever the input says (docs/development.md
// "Hardening"): the number of trajectory rows and the size of an input file.
// (Deep JSON nesting needs no limit: nlohmann's parser is not recursive, and
// 3 million nested arrays parse in bounded stack; a test keeps it so.)
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "traj/io/scenario.hpp"
#include "traj/result.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

inline constexpr double kMaxRows = 1e7;                            // trajectory rows per scenario
inline constexpr std::size_t kMaxFileBytes = 64u * 1024u * 1024u;  // scenario, table or motor file
// Steps of a fixed-step run (rk4, euler) over solver.max_time when solver.max_steps is not
// given (its default, twice max_time / dt, would not bound it): minutes of computing.
inline constexpr double kMaxFixedSteps = 1e9;
// The smallest solver.rtol: about 4.5 times the double epsilon (2.2e-16); below it no step
// meets the tolerance.
inline constexpr double kMinRtol = 1e-15;

// Upper bound (s) on the simulated time: the closed-form time of flight when
// it applies (it samples the whole flight), else solver.max_time.
double time_bound(const Scenario& s);

// Throws InputError naming the source and `origin` ("output.interval",
// "--interval") when `interval` would give more than kMaxRows rows.
void check_row_count(const Scenario& s, double interval, std::string_view origin);

// Why a run did not give the answer that was asked, or empty when it did:
// a default limit reached (solver.max_time or max_steps the user did not
// set), a step-size underflow, a non-finite state, or a rocket that never
// lifts off (no_liftoff). A limit the user set
// and reached is a result, not a failure. The CLI warns and exits 5.
std::optional<std::string> incomplete_reason(const Scenario& s, const Summary& sum);

// Why a finished run has no impact, or empty when it has one or is
// incomplete: the target plane lies above the apex (status ground), for the
// closed form and the integrator alike. The CLI warns and exits 6 (no solution).
std::optional<std::string> unreached_reason(const Scenario& s, const Summary& sum);

// Why an impact is probably not what was meant, or empty: the flight ended at
// launch (t = 0), launched level or downward from the target plane. The CLI
// warns; the exit code stays 0 (the answer is exact: range 0).
std::optional<std::string> launch_end_reason(const Scenario& s, const Summary& sum);

}  // namespace io
}  // namespace traj
