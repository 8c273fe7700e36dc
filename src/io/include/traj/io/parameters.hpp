#pragma once
// Scenario values that sweeps and Monte Carlo runs vary, by dotted path
// ("launch.angle", "wind.2"). The scenario is parsed once; the common paths
// are set directly on the SI Problem through a small setter table (values in
// the scenario's unit system), so a million points need no JSON. Any other
// path, or a value the setter cannot take as is (out of range, conflicts
// with the file), re-parses the scenario with the value as a --set override,
// which also gives the usual error message.
#include <memory>
#include <string>
#include <vector>

#include "traj/io/scenario.hpp"

namespace traj::io {

class Varier {
 public:
  // `text` is one scenario document (an object). Throws InputError for a
  // scenario that is invalid before any value is varied.
  Varier(const std::string& text, const SourceInfo& src, const std::vector<Override>& overrides,
         const std::vector<std::string>& paths);
  ~Varier();
  Varier(Varier&&) noexcept;

  const Scenario& base() const;
  const std::vector<std::string>& paths() const;
  // True when path i is set directly (no re-parse).
  bool direct(std::size_t i) const;

  // `out` becomes the base scenario with path i = values[i] (bare numbers in
  // the scenario's unit system). Thread-safe. Throws InputError naming the path.
  void apply(const std::vector<double>& values, Scenario& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace traj::io
