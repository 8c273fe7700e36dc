#include "traj/designs.hpp"

#include <bit>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "traj/random.hpp"

namespace traj {

namespace {
// The counter streams of the permutations, apart from the parameters' draws (streams 2p, 2p + 1).
constexpr std::uint64_t kPermutationStream = std::uint64_t{1} << 41;
// The Sobol' scrambles' streams: 2p for dimension p's matrix (its row r as sample r), 2p + 1
// for its digital shift.
constexpr std::uint64_t kSobolStream = std::uint64_t{1} << 42;
}  // namespace

ScrambledSobol::ScrambledSobol(const std::vector<SobolDimension>& table, std::size_t params,
                               std::optional<std::uint64_t> seed)
    : v_(params), shift_(params, 0) {
  if (params > 1 + table.size()) {
    throw std::invalid_argument(std::to_string(params) + " dimensions, more than the " +
                                std::to_string(1 + table.size()) + " of the direction numbers");
  }
  for (std::size_t p = 0; p < params; ++p) {
    std::array<std::uint64_t, 32>& v = v_[p];  // v[k] = m_(k+1) / 2^(k+1) as 64 digits
    if (p == 0) {
      for (unsigned k = 0; k < 32; ++k) v[k] = std::uint64_t{1} << (63 - k);
    } else {
      const SobolDimension& d = table[p - 1];
      const unsigned s = d.degree;
      if (s == 0 || d.m.size() != s) {
        throw std::invalid_argument("direction numbers of dimension " + std::to_string(p + 1));
      }
      for (unsigned k = 0; k < 32; ++k) {
        if (k < s) {
          v[k] = std::uint64_t{d.m[k]} << (63 - k);
          continue;
        }
        // Sobol's recurrence: v_k = v_(k-s) ^ (v_(k-s) >> s) ^ sum_j a_j v_(k-j).
        std::uint64_t x = v[k - s] ^ (v[k - s] >> s);
        for (unsigned j = 1; j < s; ++j) {
          if ((d.coefficients >> (s - 1 - j)) & 1U) x ^= v[k - j];
        }
        v[k] = x;
      }
    }
    if (!seed) continue;
    // The linear matrix scramble: digit r (r = 0 the first, bit 63) of L v is the parity of
    // row r of L and v; row r has its diagonal and random digits 0..r-1.
    std::array<std::uint64_t, 64> rows{};
    for (unsigned r = 0; r < 64; ++r) {
      const std::uint64_t earlier = r == 0 ? 0 : ~std::uint64_t{0} << (64 - r);  // digits 0..r-1
      rows[r] = (counter_bits(*seed, r, kSobolStream + 2 * p) & earlier) | (std::uint64_t{1} << (63 - r));
    }
    for (std::uint64_t& x : v) {
      std::uint64_t y = 0;
      for (unsigned r = 0; r < 64; ++r) y |= static_cast<std::uint64_t>(std::popcount(rows[r] & x) & 1) << (63 - r);
      x = y;
    }
    shift_[p] = counter_bits(*seed, 0, kSobolStream + 2 * p + 1);
  }
}

std::uint64_t ScrambledSobol::digits(std::uint64_t i, std::size_t p) const {
  const std::array<std::uint64_t, 32>& v = v_[p];
  std::uint64_t x = shift_[p];
  for (std::uint64_t g = i ^ (i >> 1), k = 0; g != 0 && k < 32; g >>= 1, ++k) {  // the Gray code of i
    if (g & 1U) x ^= v[k];
  }
  return x;
}

double ScrambledSobol::uniform(std::uint64_t i, std::size_t p) const {
  return static_cast<double>(((digits(i, p) >> 12) << 1) | 1U) * 0x1.0p-53;
}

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
