#pragma once
// Variance-based sensitivity indices (Sobol' indices) from Saltelli's sampling design: two
// independent N-row matrices A and B of the k inputs, and for each input i the matrix AB_i,
// A with its column i taken from B; N (k + 2) evaluations of the model in all. The Jansen
// estimators (Jansen 1999; Saltelli et al. 2010, "Variance based sensitivity analysis of model
// output", table 2):
//   total   S_Ti = (1 / 2N) sum_j (f(A)_j - f(AB_i)_j)^2 / V
//   first   S_i  = (V - (1 / 2N) sum_j (f(B)_j - f(AB_i)_j)^2) / V
// with V the variance of f over A and B together. Their intervals are bootstrap percentile
// intervals over the rows (resampled with counter-based draws of the seed: the same for a seed).
#include <cstdint>
#include <span>
#include <vector>

#include "traj/stats.hpp"

namespace traj {

struct SensitivityIndex {
  double first = kUndefined, total = kUndefined;
  Interval first_ci, total_ci;
};

// The number of bootstrap resamples of the intervals.
inline constexpr int kBootstrapResamples = 500;

// fa, fb: f over the rows of A and B; fab[i]: f over the rows of AB_i (each of the same N rows).
// One index per input; NaN for N < 2 or no variance.
std::vector<SensitivityIndex> sobol_indices(std::span<const double> fa, std::span<const double> fb,
                                            const std::vector<std::vector<double>>& fab, double confidence,
                                            std::uint64_t seed, int resamples = kBootstrapResamples);

}  // namespace traj
