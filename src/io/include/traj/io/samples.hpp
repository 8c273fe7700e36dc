#pragma once
// Monte Carlo records: one JSON line (or CSV row) per sample, in the
// scenario's units, written with shortest round-trip numbers so that a merge
// of shard files reads back exactly the values the run used; and the
// statistics of a run or a merge. Both are field tables (src/io/samples.cpp).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "traj/io/scenario.hpp"
#include "traj/result.hpp"
#include "traj/stats.hpp"
#include "traj/status.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

// Which run a sample belongs to, carried by every per-sample record and by the statistics of a
// run or shard, so that --merge can tell the shards of one run from others: the scenario's name
// and digest (Varier::digest), the seed, the distributions drawn from (in parameter order, the
// order the draws depend on), the run's sample count N and the shard K/M.
struct RunIdentity {
  std::string name;
  std::string digest;
  std::uint64_t seed = 0;
  std::string vary;  // "launch.speed~normal(70 1.5);wind.2~uniform(-3 3)", scenario units, exact numbers
  std::uint64_t samples = 0;  // N, of the whole run
  std::uint64_t shard_k = 0, shard_m = 1;
};

struct SampleRecord {
  std::uint64_t sample = 0;
  // How the sample's run ended; none: the draw was no valid scenario ("error" in the files).
  std::optional<Status> status;
  std::string error;   // when the draw was no valid scenario
  UnitSystem units = UnitSystem::si;
  std::vector<double> values;  // the drawn inputs, in the order of `paths`
  // In the scenario's units; NaN where absent (null in JSON, empty in CSV): every impact figure
  // of a sample that did not reach the target plane, and the apex of one that never rose.
  double range = kUndefined;    // horizontal distance of the impact from the launch point
  double lateral = kUndefined;  // the impact's offset z from the launch point (to the right of the line of fire)
  double apex = kUndefined, time_of_flight = kUndefined, impact_speed = kUndefined;
  double impact_x = kUndefined, impact_z = kUndefined;  // downrange and lateral offset of the impact from the launch point
  // A scenario with a target plane (target.distance): the hit on it, NaN for a sample that
  // did not reach it; drop and windage against the line of sight in in (English) or cm (SI).
  bool has_target = false;
  double target_time = kUndefined, target_speed = kUndefined;
  double target_drop = kUndefined, target_windage = kUndefined;
  double target_drop_moa = kUndefined, target_windage_moa = kUndefined;
};

// The sample's figures from its run, in the scenario's units: the status, the
// apex, and the impact's when it reached the target plane.
void set_sample_result(SampleRecord& r, const Scenario& s, const Summary& sum);

// {"sample":i,"units":"si","name":...,"digest":...,"seed":1,"vary":...,"run_samples":N,"shard":"K/M",
//  "launch.speed":70.3,...,"status":"impact","range":...}
void append_sample_json(std::string& out, const SampleRecord& r, const std::vector<std::string>& paths,
                        const RunIdentity& id);
// sample,units,name,digest,seed,vary,run_samples,shard,PATH...,status,range,lateral,...,impact_z,error:
// the JSON's fields, in its order.
std::string sample_csv_header(const std::vector<std::string>& paths);
void append_sample_csv(std::string& out, const SampleRecord& r, const std::vector<std::string>& paths,
                       const RunIdentity& id);

// Reads one JSON line written by append_sample_json. `where` names the file
// and line for errors (InputError). The drawn values are not read back. A file
// written before `drift` was renamed `lateral` is read as well (its `drift` is the lateral offset),
// and one written before records carried their run's identity (`id` is then left empty).
SampleRecord parse_sample_json(std::string_view line, const std::string& where, std::optional<RunIdentity>& id);

// The run's vary text (RunIdentity::vary): "PATH~normal(MEAN SD)" or "PATH~uniform(LOW HIGH)",
// joined by ';', each number exact (no comma, so a CSV field needs no quotes).
void append_vary_identity(std::string& out, const std::string& path, bool normal, double a, double b);

// --until FIGURE.STAT=HALFWIDTH: a statistic whose confidence interval must be narrower.
// FIGURE is a spread of the statistics (range, lateral, apex, time_of_flight, impact_speed,
// target_time, target_speed, target_drop, target_windage, target_drop_moa,
// target_windage_moa), STAT one of mean, stddev, p05, p50, p95; HALFWIDTH a bare number in
// the figure's unit as the statistics print it, or a quantity of its dimension ("0.5 m").
struct StopRule {
  std::string text;        // as given, for messages
  std::size_t figure = 0;  // index into the spreads
  std::size_t stat = 0;    // mean, stddev, p05, p50, p95
  double halfwidth = 0.0;  // > 0, in the figure's unit
  std::string unit;        // the figure's unit ("m", "in", "MOA")
};
// Throws InputError naming --until for an unknown figure or statistic, a half-width that is not
// a positive number, or a unit of another dimension.
StopRule parse_stop_rule(const std::string& text, UnitSystem u);

// --hit ZONE: a region a sample's hit falls in or not, and the fraction of the samples that do.
//   target.circle=R        on the target plane (target.distance), radius R around the point of aim
//   target.rect=W,H        on the target plane, W wide and H high, centred on the point of aim
//   ground.circle=R[@X,Z]  on the ground, radius R around the impact offset (X, Z) from the
//                          launch point (default the launch point itself)
//   ground.polygon=X,Z;X,Z;X,Z...  on the ground, the polygon of those offsets (>= 3, even-odd rule)
// Bare numbers are in the unit the statistics print the coordinates in: in or cm on the target
// plane (as target_drop, target_windage), the scenario's m or ft on the ground (impact_x,
// impact_z); any length unit may be given ("5 in", "0.3 km").
struct HitZone {
  std::string text;  // as given
  bool target = false;  // the target plane; else the ground
  enum class Shape { circle, rect, polygon } shape = Shape::circle;
  double radius = 0.0, width = 0.0, height = 0.0;
  double cx = 0.0, cz = 0.0;  // a ground circle's centre
  std::vector<std::pair<double, double>> vertices;  // a polygon's (x, z)
};
// Throws InputError naming --hit for an unknown zone, a size that is not > 0, or a polygon of
// fewer than 3 vertices.
HitZone parse_hit_zone(const std::string& text, UnitSystem u);
// Whether the sample's hit (on the target plane, or its impact on the ground) is in the zone; a
// sample that did not reach the zone's plane misses it.
bool in_zone(const HitZone& zone, const SampleRecord& r);

// A figure of the records by its name in them (range, lateral, apex, time_of_flight,
// impact_speed, impact_x, impact_z, and the target_* ones): its values over the records the
// statistics take it from (a target figure from the hits on the target plane, the others from
// the landings), and the unit they are in ("m", "in", "MOA"). Throws InputError naming
// --histogram for an unknown name.
struct FigureValues {
  std::string unit;
  std::vector<double> values;
};
FigureValues figure_values(const std::vector<SampleRecord>& records, std::string_view name, UnitSystem u);

// --sensitivity: one JSON line, the run's identity, then `sensitivity`, a list of
// {output, input, rows, variance, first, first_lo, first_hi, total, total_lo, total_hi}: each
// varied input's first-order and total Sobol' index for each figure of the samples (the Jansen
// estimators, traj/sensitivity.hpp), with bootstrap intervals at `confidence`. `evaluations`
// are the N (k + 2) runs of Saltelli's design in order: A's N rows, B's, then AB_i's for each
// input i. A row whose figure is absent (a failed draw, no impact) in any of its k + 2 runs is
// left out of that figure's indices (`rows` counts those kept).
void append_sensitivity_json(std::string& out, const RunIdentity& id, UnitSystem units, double confidence,
                             const std::vector<std::string>& paths, const std::vector<SampleRecord>& evaluations,
                             std::uint64_t n);

// The statistics of a run or a merge, fed the records in sample order:
// streaming moments, exact percentiles from the values kept (at most
// kMaxExactSamples samples a run), the dispersion ellipse streamed.
// Statistics over no values (no impact, no apex) are null.
class SampleStatistics {
 public:
  explicit SampleStatistics(std::uint64_t expected = 0);
  // The --hit zones whose fraction hit the statistics report (before the first add).
  void set_zones(std::vector<HitZone> zones);
  void add(const SampleRecord& r);
  std::uint64_t samples() const { return samples_; }
  std::uint64_t failed() const { return failed_; }
  // Half the width of the rule's interval at `confidence` over the samples so far (NaN while
  // an end is undefined: too few values).
  double halfwidth(const StopRule& rule, double confidence);

  // What the statistics' line says before them: the run's identity and units, and a merge's
  // number of files.
  // The run's identity (none: a merge of records written before they carried it); `shard` is
  // left out of a merge's, whose `merged` counts the files.
  struct Head {
    std::optional<RunIdentity> id;
    std::optional<std::uint64_t> merged;
    UnitSystem units = UnitSystem::si;
    bool shard = true;
    double confidence = kDefaultConfidence;  // of the intervals (--confidence)
    std::optional<std::uint64_t> max_samples;  // --until: the most samples the run would have drawn
  };
  // One JSON line: name, merged, units, seed, shard, digest, vary, run_samples, then samples,
  // impacts, not_impact, failed, a spread for range, lateral, apex, time_of_flight,
  // impact_speed (each with its intervals at head.confidence), and the dispersion ellipse
  // (with its axes' intervals); with a target plane also on_target, a spread
  // for each target figure and the target's ellipse of (windage, drop).
  void append_json(std::string& out, const Head& head);

 private:
  std::uint64_t samples_ = 0, impacts_ = 0, targets_ = 0, other_ = 0, failed_ = 0;
  bool has_target_ = false;
  SpreadAccumulator range_, lateral_, apex_, tof_, speed_;
  SpreadAccumulator target_time_, target_speed_, target_drop_, target_windage_, target_drop_moa_, target_windage_moa_;
  SpreadAccumulator* spread(std::size_t figure);  // in StopRule::figure's order
  std::vector<HitZone> zones_;
  std::vector<std::uint64_t> hits_;  // of each zone
  DispersionAccumulator dispersion_, target_dispersion_;
};

}  // namespace io
}  // namespace traj
