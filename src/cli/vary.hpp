#pragma once
// What sweep and montecarlo share: loading the one scenario they vary, and
// the varied values as leading CSV columns / JSON keys.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "traj/io/batch.hpp"
#include "traj/io/parameters.hpp"

namespace traj::cli {

constexpr std::size_t kMaxPoints = 1'000'000'000;

struct Axis;

// The paths of --vary specs ("path=..."), in order; throws InputError for a spec with no path.
std::vector<std::string> varied_paths(const std::vector<std::string>& specs);

// The grid of --vary specs ("path=start:stop:step" inclusive, or "path=a,b,c"):
// point i of size() gives one value per path, the last path changing fastest.
// Values are read by the varier (path i of `varier` is the path of spec i):
// bare numbers in the scenario's units, or each with a unit of the path's
// dimension ("50 mph,60 mph", "10 mph:30 mph:5 mph"), in the scenario's units.
class Grid {
 public:
  Grid(const std::vector<std::string>& specs, const io::Varier& varier);  // throws InputError
  ~Grid();
  const std::vector<std::string>& paths() const { return paths_; }
  std::size_t size() const { return size_; }
  void point(std::size_t index, std::vector<double>& values) const;

 private:
  std::vector<std::unique_ptr<Axis>> axes_;
  std::vector<std::string> paths_;
  std::size_t size_ = 1;
};

// The options of --vary specs, as given ("--vary launch.speed=50,60"), for messages.
std::vector<std::string> vary_options(const std::vector<std::string>& specs);

// Reads and parses the single scenario of `path` with the --set overrides,
// to vary `paths`; what[i] is path i's option as given. Before any point
// runs, throws InputError naming the option for a path with an unknown key,
// a path given twice (across --vary, --vary-normal and --vary-uniform), and a
// path that cannot apply to the scenario (io::Varier).
// `command` ("sweep") names the subcommand when the file holds JSON Lines of several scenarios.
io::Varier load_varier(const std::string& path, const ScenarioInput& in, const std::vector<std::string>& paths,
                       const std::vector<std::string>& what, std::string_view command);

// "launch.angle,wind.2," (each path a CSV column, then the summary header's); with
// `units` (--header-units), each path with the unit its values are in: "launch.speed[ft/s]".
void append_value_header(std::string& out, const std::vector<std::string>& paths);
void append_value_header(std::string& out, const io::Varier& v, std::optional<io::UnitSystem> units);
void append_value_fields(std::string& out, const std::vector<double>& values);
// "launch.angle=91.2, wind.speed=-0.5": the varied values of a point or sample, for its warning line.
std::string describe_values(const std::vector<std::string>& paths, const std::vector<double>& values);

// Runs and formats a block of varied points (values[k] is point first + k),
// solved together (traj/batch.hpp: in SIMD lanes where the scenario
// allows): a summary row/line or an error record each, in order; each run
// goes to warnings.result. errors[k] says why point first + k is invalid
// ("" when it ran).
void summarize_points(std::string& out, const io::Varier& v,
                      const std::vector<std::vector<double>>& values, std::size_t first, bool csv, Warnings& warnings,
                      std::vector<std::string>& errors);

}  // namespace traj::cli
