#include "traj/sensitivity.hpp"

#include <algorithm>
#include <cmath>

#include "traj/random.hpp"

namespace traj {

namespace {

// The Jansen estimators over the rows `rows` (indices into the N rows, repeats allowed).
void estimate(std::span<const double> fa, std::span<const double> fb, const std::vector<std::vector<double>>& fab,
              const std::vector<std::size_t>& rows, std::vector<double>& first, std::vector<double>& total) {
  Moments m;
  for (std::size_t j : rows) {
    m.add(fa[j]);
    m.add(fb[j]);
  }
  const double v = m.variance();
  const double n2 = 2.0 * static_cast<double>(rows.size());
  for (std::size_t i = 0; i < fab.size(); ++i) {
    double st = 0.0, sf = 0.0;
    for (std::size_t j : rows) {
      const double da = fa[j] - fab[i][j], db = fb[j] - fab[i][j];
      st += da * da;
      sf += db * db;
    }
    total[i] = v > 0.0 ? st / n2 / v : kUndefined;
    first[i] = v > 0.0 ? (v - sf / n2) / v : kUndefined;
  }
}

}  // namespace

std::vector<SensitivityIndex> sobol_indices(std::span<const double> fa, std::span<const double> fb,
                                            const std::vector<std::vector<double>>& fab, double confidence,
                                            std::uint64_t seed, int resamples) {
  const std::size_t k = fab.size(), n = fa.size();
  std::vector<SensitivityIndex> out(k);
  if (n < 2) return out;
  std::vector<std::size_t> rows(n);
  for (std::size_t j = 0; j < n; ++j) rows[j] = j;
  std::vector<double> first(k), total(k);
  estimate(fa, fb, fab, rows, first, total);
  for (std::size_t i = 0; i < k; ++i) {
    out[i].first = first[i];
    out[i].total = total[i];
  }
  // Bootstrap: resample r draws row j of its N from (seed, r, j), stream 1 << 40 (apart from the
  // inputs' streams).
  std::vector<std::vector<double>> bf(k), bt(k);
  for (int r = 0; r < resamples; ++r) {
    for (std::size_t j = 0; j < n; ++j) {
      const double u = counter_uniform(seed, static_cast<std::uint64_t>(r) * n + j, std::uint64_t{1} << 40);
      rows[j] = std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
    }
    estimate(fa, fb, fab, rows, first, total);
    for (std::size_t i = 0; i < k; ++i) {
      if (std::isfinite(first[i])) bf[i].push_back(first[i]);
      if (std::isfinite(total[i])) bt[i].push_back(total[i]);
    }
  }
  const double tail = 0.5 * (1.0 - confidence);
  const auto interval = [&](std::vector<double>& v) {
    Interval ci;
    if (v.size() < 2) return ci;
    std::sort(v.begin(), v.end());
    ci.lo = percentile(v, tail);
    ci.hi = percentile(v, 1.0 - tail);
    return ci;
  };
  for (std::size_t i = 0; i < k; ++i) {
    out[i].first_ci = interval(bf[i]);
    out[i].total_ci = interval(bt[i]);
  }
  return out;
}

}  // namespace traj
