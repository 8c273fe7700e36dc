#pragma once
// The Sobol' direction numbers built into traj: data/sobol_joe_kuo.txt, the first 64
// dimensions of Joe & Kuo's set new-joe-kuo-6.21201 (data/README.md), read into the core's
// table on first use.
#include <vector>

#include "traj/designs.hpp"

namespace traj::io {

// Rows for dimensions 2..64 (dimension 1 is implicit); parsed once, checked (degree, odd m_k < 2^k).
const std::vector<SobolDimension>& sobol_direction_numbers();

}  // namespace traj::io
