#include "traj/designs.hpp"

#include <cmath>
#include <numeric>
#include <utility>

#include "traj/random.hpp"

namespace traj {

namespace {
// The counter streams of the permutations, apart from the parameters' draws (streams 2p, 2p + 1).
constexpr std::uint64_t kPermutationStream = std::uint64_t{1} << 41;
}  // namespace

LatinHypercube::LatinHypercube(std::uint64_t seed, std::uint64_t n, std::size_t params)
    : seed_(seed), n_(n), strata_(params) {
  for (std::size_t p = 0; p < params; ++p) {
    std::vector<std::uint32_t>& s = strata_[p];
    s.resize(static_cast<std::size_t>(n));
    std::iota(s.begin(), s.end(), std::uint32_t{0});
    // Fisher-Yates, position i swapped with one of 0..i drawn from (seed, i, stream + p).
    for (std::uint64_t i = n; i-- > 1;) {
      const double u = counter_uniform(seed, i, kPermutationStream + p);
      const auto j = std::min<std::uint64_t>(i, static_cast<std::uint64_t>(u * static_cast<double>(i + 1)));
      std::swap(s[static_cast<std::size_t>(i)], s[static_cast<std::size_t>(j)]);
    }
  }
}

double LatinHypercube::uniform(std::uint64_t i, std::size_t p) const {
  const double jitter = counter_uniform(seed_, i, 2 * p) - 0x1.0p-54;  // in (0, 1)
  return (static_cast<double>(strata_[p][static_cast<std::size_t>(i)]) + jitter) / static_cast<double>(n_);
}

double normal_quantile(double u) {
  double lo = -40.0, hi = 40.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < u ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace traj
