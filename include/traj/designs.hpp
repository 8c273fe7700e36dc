#pragma once
// Sampling designs beyond independent draws: the Latin hypercube (McKay, Beckman & Conover
// 1979). Each parameter's N values fall one in each of N equal-probability strata, the strata
// assigned to the samples by a permutation drawn from the seed, each value uniform within its
// stratum. Like the independent draws, sample i's values depend only on (seed, N, i): the
// permutations are the same in every shard of a run.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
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

// One dimension's Sobol' direction numbers as Joe and Kuo publish them: the degree s of its
// primitive polynomial, the polynomial's inner coefficients a (bit s - 2 the coefficient of
// x^(s-1), ..., bit 0 that of x) and the initial direction numbers m_1..m_s (m_k odd, < 2^k).
struct SobolDimension {
  unsigned degree = 0;
  std::uint32_t coefficients = 0;
  std::vector<std::uint32_t> m;
};

// Sobol' points (Sobol' 1967; Antonov & Saleev's Gray-code order, so the first 2^m points are
// those of the classic sequence) in `params` dimensions: dimension 1 is van der Corput's, and
// dimension d >= 2 is row d - 2 of `table`. With a seed, each dimension is scrambled by
// Matousek's linear matrix scramble (its 32 direction numbers multiplied by a random
// lower-triangular binary 64 x 64 matrix with a unit diagonal) and a random digital shift
// (its 64 digits XORed with random bits), all drawn from the seed: still a (t, s)-sequence,
// each point uniform on (0, 1)^s. Like the independent draws, point i depends only on
// (seed, i, p), the same in every shard. At most 2^32 points.
class ScrambledSobol {
 public:
  static constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 32;
  // Throws std::invalid_argument when params > 1 + table.size().
  ScrambledSobol(const std::vector<SobolDimension>& table, std::size_t params, std::optional<std::uint64_t> seed);
  // Point i's 64 binary digits in dimension p: the point is digits / 2^64, in [0, 1).
  std::uint64_t digits(std::uint64_t i, std::size_t p) const;
  // Point i's coordinate p, in (0, 1): its first 52 digits and half a unit of the 52nd.
  double uniform(std::uint64_t i, std::size_t p) const;

 private:
  std::vector<std::array<std::uint64_t, 32>> v_;  // [p][k]: direction number k + 1, scrambled
  std::vector<std::uint64_t> shift_;              // [p]
};

// The standard normal quantile of u in (0, 1) (by bisection on std::erfc: to the last bit).
double normal_quantile(double u);

}  // namespace traj
