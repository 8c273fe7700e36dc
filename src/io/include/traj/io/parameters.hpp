#pragma once
// Scenario values that sweeps, Monte Carlo runs and plot --vary vary, by
// dotted path ("launch.angle", "wind.2"). The scenario is parsed once; each
// point sets its values (bare numbers in the scenario's unit system) on the
// scenario's typed values and derives the Problem again, through the same
// derivation the parser uses, so a varied point is exactly `--set
// path=value`. A path that is not a plain number in the scenario (a string,
// a flag, a key --set would create inside an array) goes through --set's
// own route: the value as an override on the JSON document, parsed again.
//
// The zero belongs to the rifle: a scenario's launch.zero is solved once, on
// the base scenario, and every point flies with that bore angle above the
// line of sight (a speed sweep shows where each speed strikes, not each speed
// zeroed; a varied launch.look_angle tilts the sight and the bore together).
// Only a varied launch.zero or launch.sight_height solves the zero again at
// each point.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "traj/aim.hpp"
#include "traj/io/scenario.hpp"
#include "traj/io/units.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

class Varier {
 public:
  // `text` is one scenario document (an object). Throws InputError for a
  // scenario that is invalid before any value is varied, and for a path that
  // cannot apply to it (a key the scenario's form does not hold, as wind.from
  // with a wind given as [x, y, z]; a key that takes no number), found once
  // here on the nominal scenario rather than at every point. `what[i]` names
  // path i's option in that message ("--vary wind.from=0:90:1"; "--vary PATH"
  // when not given).
  Varier(const std::string& text, const SourceInfo& src, const std::vector<Override>& overrides,
         const std::vector<std::string>& paths, const std::vector<std::string>& what = {});
  ~Varier();
  Varier(Varier&&) noexcept;

  const Scenario& base() const;
  const std::vector<std::string>& paths() const;
  // The scenario's digest: 16 hex digits of FNV-1a (64-bit) over its JSON after the --set
  // overrides, keys sorted and whitespace dropped, so the same scenario however it is written
  // (not the files it names: a motor, a Cd table). Identifies a Monte Carlo run's shards.
  std::string digest() const;
  // True when path i is set directly (no re-parse).
  bool direct(std::size_t i) const;

  // The dimension of path i's values (nullopt: no unit is known for it).
  std::optional<Dim> dim(std::size_t i) const;

  // The value of path i written as `text`, in the unit system apply() takes:
  // a bare number as it is (the scenario's units, as --set reads it), a number
  // with a unit of the path's dimension ("50 mph", "0.5 rad") converted to it.
  // Throws InputError naming `what` (the option, e.g. "--vary launch.speed=50 kg").
  double value(std::size_t i, std::string_view text, std::string_view what) const;

  // `out` becomes the base scenario with path i = values[i] (bare numbers in
  // the scenario's unit system). Thread-safe. Throws InputError naming the path.
  void apply(const std::vector<double>& values, Scenario& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// aim's candidates: the scenario's values with the launch given as speed,
// elevation and azimuth and the target plane moved, derived again. Empty for
// a launch the scenario does not allow. A declared launch case is dropped
// (the candidate's heights decide it).
LaunchFamily launch_family(const Scenario& s);

}  // namespace io
}  // namespace traj
