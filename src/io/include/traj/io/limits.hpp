#pragma once
// Hard limits that keep a run bounded whatever the input says (README
// "Hardening"): the number of trajectory rows and the size of an input file.
// (Deep JSON nesting needs no limit: nlohmann's parser is not recursive, and
// 3 million nested arrays parse in bounded stack; a test keeps it so.)
#include <cstddef>
#include <string_view>

#include "traj/io/scenario.hpp"

namespace traj::io {

inline constexpr double kMaxRows = 1e7;                            // trajectory rows per scenario
inline constexpr std::size_t kMaxFileBytes = 64u * 1024u * 1024u;  // scenario, table or motor file

// Upper bound (s) on the simulated time: the closed-form time of flight when
// it applies (it samples the whole flight), else solver.max_time.
double time_bound(const Scenario& s);

// Throws InputError naming the source and `origin` ("output.interval",
// "--interval") when `interval` would give more than kMaxRows rows.
void check_row_count(const Scenario& s, double interval, std::string_view origin);

}  // namespace traj::io
