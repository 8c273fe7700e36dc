#pragma once
// Sampling designs beyond independent draws: the Latin hypercube (McKay, Beckman & Conover
// 1979). Each parameter's N values fall one in each of N equal-probability strata, the strata
// assigned to the samples by a permutation drawn from the seed, each value uniform within its
// stratum. Like the independent draws, sample i's values depend only on (seed, N, i): the
// permutations are the same in every shard of a run.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace traj {

class LatinHypercube {
 public:
  // N samples (at most 2^32) of `params` parameters.
  LatinHypercube(std::uint64_t seed, std::uint64_t n, std::size_t params);
  // Sample i's value of parameter p, uniform in (0, 1): (its stratum + a uniform jitter) / N.
  double uniform(std::uint64_t i, std::size_t p) const;

 private:
  std::uint64_t seed_, n_;
  std::vector<std::vector<std::uint32_t>> strata_;  // [p][i]
};

// The standard normal quantile of u in (0, 1) (by bisection on std::erfc: to the last bit).
double normal_quantile(double u);

}  // namespace traj
