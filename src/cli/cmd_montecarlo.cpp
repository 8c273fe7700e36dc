// traj montecarlo: dispersion of range, lateral offset, apex, time of flight and
// impact speed under uncertain inputs (--vary-normal, --vary-uniform).
// Sample i draws from (seed, i, parameter) only, so shards (--shard K/M, a
// block of the samples each) compute exactly the samples of the single run, and --merge of their
// per-sample files reproduces the single run's statistics bit for bit
// (statistics are computed in sample order from the values as printed).
#include <algorithm>
#include <bit>
#include <cmath>
#include <memory>
#include <functional>
#include <map>
#include <optional>
#include <queue>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "parallel.hpp"
#include "progress.hpp"
#include "usage.hpp"
#include "traj/io/batch.hpp"
#include "traj/io/error.hpp"
#include "traj/io/samples.hpp"
#include "traj/io/sobol.hpp"
#include "traj/io/writers.hpp"
#include "traj/batch.hpp"
#include "traj/designs.hpp"
#include "traj/random.hpp"
#include "traj/stats.hpp"
#include "vary.hpp"

namespace traj::cli {

namespace {

struct Uncertain {
  std::string path;
  bool normal = true;
  std::string what, a_text, b_text;  // the option as given ("--vary-normal launch.speed=70,1.5"), its two values
  double a = 0.0, b = 0.0;  // mean, sd (normal) or low, high (uniform); scenario units
};

struct McOptions {
  ScenarioInput input;
  std::vector<std::string> normal, uniform, merge;
  std::uint64_t samples = 0;
  std::uint64_t seed = 1;
  std::string shard;
  std::string samples_out;
  std::string samples_format = "json";
  std::string output;
  unsigned jobs = 0;
  double confidence = kDefaultConfidence;
  std::vector<std::string> until;
  std::vector<std::string> hit;
  bool sensitivity = false;
  std::string sampler = "random";
};

Uncertain parse_uncertain(const std::string& text, bool normal) {
  const char* flag = normal ? "--vary-normal" : "--vary-uniform";
  const std::size_t eq = text.find('=');
  const std::size_t comma = text.find(',', eq == std::string::npos ? 0 : eq);
  const char* shape = normal ? "key.path=mean,sd" : "key.path=low,high";
  if (eq == std::string::npos || eq == 0 || comma == std::string::npos) {
    throw io::InputError(fmt::format("{} {}: expected {}", flag, text, shape));
  }
  Uncertain u;
  u.path = text.substr(0, eq);
  u.normal = normal;
  u.what = fmt::format("{} {}", flag, text);
  u.a_text = text.substr(eq + 1, comma - eq - 1);
  u.b_text = text.substr(comma + 1);
  return u;
}

// The two values in the scenario's units: bare numbers as they are, or each
// with a unit of the path's dimension ("70 mph,1.5 mph"); path `index` of `v`.
void read_values(Uncertain& u, std::size_t index, const io::Varier& v) {
  u.a = v.value(index, u.a_text, u.what);
  u.b = v.value(index, u.b_text, u.what);
  if (io::split_quantity(u.a_text)->unit.empty() != io::split_quantity(u.b_text)->unit.empty()) {
    throw io::InputError(fmt::format("{}: give a unit on both values or on none (bare numbers are in the scenario's "
                                     "{} units)",
                                     u.what, io::to_string(v.base().units)));
  }
  if (u.normal && u.b < 0.0) throw io::InputError(fmt::format("{}: the standard deviation must be >= 0", u.what));
  if (!u.normal && u.b < u.a) throw io::InputError(fmt::format("{}: low must be <= high", u.what));
}

// One --merge file: its records one at a time, checked to come in sample order.
struct MergeSource {
  explicit MergeSource(const std::string& f) : file(f), reader(f) {}
  std::string file;
  io::DocumentReader reader;
  io::SampleRecord head;  // the current record
  std::optional<io::RunIdentity> id;  // its run's identity (none: written before records carried it)
  std::string where;      // its file:line
  bool any = false;

  // Reads the next record into head; false at the end of the file.
  bool next() {
    io::Document d;
    if (!reader.next(d)) return false;
    where = d.line > 0 ? fmt::format("{}:{}", file, d.line) : file;
    const std::uint64_t last = head.sample;
    head = io::parse_sample_json(d.text, where, id);
    if (any && head.sample == last) {
      throw io::InputError(fmt::format("{}: sample {} appears twice", where, head.sample));
    }
    if (any && head.sample < last) {
      throw io::InputError(fmt::format("{}: sample {} after sample {}: a per-sample file must be in sample order, "
                                       "as montecarlo writes it (shard files separately, or concatenated in K order)",
                                       where, head.sample, last));
    }
    any = true;
    return true;
  }
};

// The shards of one run: every record's identity against the first's, each shard in one file,
// every sample of the run once (so no shard is missing).
class ShardCheck {
 public:
  // A record of source `i` (its identity `id`, at `where`).
  void record(const std::optional<io::RunIdentity>& id, std::uint64_t sample, std::size_t i,
              const std::string& where, const std::vector<std::unique_ptr<MergeSource>>& sources) {
    if (!first_) {
      first_ = id;
      first_where_ = where;
      identified_ = id.has_value();
    }
    if (id.has_value() != identified_) {
      throw io::InputError(fmt::format("--merge: {}: {} the run's identity, unlike {} (a file from an older traj "
                                       "among newer ones)",
                                       where, id ? "carries" : "does not carry", first_where_));
    }
    if (!id) return;
    const io::RunIdentity& a = *first_;
    const io::RunIdentity& b = *id;
    const auto differs = [&](const char* what, const std::string& got, const std::string& want) {
      throw io::InputError(fmt::format("--merge: {}: not a shard of the same run as {}: {} {}, not {}", where,
                                       first_where_, what, got, want));
    };
    if (b.digest != a.digest) differs("scenario digest", b.digest, a.digest);
    if (b.seed != a.seed) differs("seed", std::to_string(b.seed), std::to_string(a.seed));
    if (b.vary != a.vary) differs("vary", quoted(b.vary), quoted(a.vary));
    if (b.samples != a.samples) differs("run_samples", std::to_string(b.samples), std::to_string(a.samples));
    if (b.shard_m != a.shard_m) {
      differs("shards", fmt::format("of {} (shard {}/{})", b.shard_m, b.shard_k, b.shard_m),
              fmt::format("{}", a.shard_m));
    }
    const Shard sh{b.shard_k, b.shard_m};
    if (sample < sh.begin(b.samples) || sample >= sh.end(b.samples)) {
      throw io::InputError(fmt::format("--merge: {}: sample {} is not in shard {} (samples {} to {})", where, sample,
                                       sh.text(), sh.begin(b.samples), sh.end(b.samples) - 1));
    }
    const auto [it, fresh] = owner_.emplace(b.shard_k, i);
    if (!fresh && it->second != i) {
      throw io::InputError(fmt::format("--merge: {}: shard {} is given twice (also in {})", where, sh.text(),
                                       sources[it->second]->file));
    }
  }

  // The next sample in order is `sample` (or the end, at nullopt): none of the run's is skipped.
  void next_sample(std::optional<std::uint64_t> sample) {
    if (!identified_) return;
    const std::uint64_t n = first_->samples, m = first_->shard_m;
    const std::uint64_t upto = sample.value_or(n);
    if (upto <= expected_) {
      if (sample) expected_ = *sample + 1;
      return;
    }
    // The shard holding the first missing sample.
    std::uint64_t lo = 0, hi = m - 1;
    while (lo < hi) {
      const std::uint64_t mid = lo + (hi - lo + 1) / 2;
      if (Shard{mid, m}.begin(n) <= expected_) lo = mid; else hi = mid - 1;
    }
    const Shard sh{lo, m};
    if (sh.begin(n) == expected_ && sh.end(n) <= upto) {
      throw io::InputError(fmt::format("--merge: shard {} (samples {} to {} of {}) is missing: none of the files "
                                       "holds it",
                                       sh.text(), sh.begin(n), sh.end(n) - 1, n));
    }
    throw io::InputError(fmt::format("--merge: samples {} to {} of shard {} are missing", expected_,
                                     std::min(upto, sh.end(n)) - 1, sh.text()));
  }

  const std::optional<io::RunIdentity>& identity() const { return first_; }

 private:
  static std::string quoted(const std::string& s) { return fmt::format("\"{}\"", io::one_line(s)); }
  std::optional<io::RunIdentity> first_;
  std::string first_where_;
  bool identified_ = false;
  std::map<std::uint64_t, std::size_t> owner_;  // shard K -> the source holding it
  std::uint64_t expected_ = 0;  // the next sample of the run
};

// --merge: the files' records merged by sample index (each file is in
// sample order), so the statistics see the samples in the single run's
// order, in constant memory but for the values kept for the percentiles.
int merge(const McOptions& o) {
  std::vector<std::unique_ptr<MergeSource>> sources;
  for (const std::string& f : o.merge) sources.push_back(std::make_unique<MergeSource>(f));
  ShardCheck shards;
  using Entry = std::pair<std::uint64_t, std::size_t>;  // (sample, source)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heads;
  const auto take = [&](std::size_t i) {
    MergeSource& src = *sources[i];
    if (!src.next()) return;
    shards.record(src.id, src.head.sample, i, src.where, sources);
    heads.emplace(src.head.sample, i);
  };
  for (std::size_t i = 0; i < sources.size(); ++i) take(i);
  io::SampleStatistics stats;
  Warnings warnings("samples");  // the error records, as the single run reports them
  bool zoned = false;  // the zones are read in the first record's units
  std::optional<io::UnitSystem> units;
  std::optional<std::uint64_t> previous;
  while (!heads.empty()) {
    const std::size_t i = heads.top().second;
    heads.pop();
    MergeSource& src = *sources[i];
    const io::SampleRecord& r = src.head;
    if (previous && *previous == r.sample) {
      throw io::InputError(
          fmt::format("--merge: {}: sample {} appears twice (overlapping shards?)", src.where, r.sample));
    }
    previous = r.sample;
    shards.next_sample(r.sample);
    if (!units) units = r.units;
    if (!zoned) {
      std::vector<io::HitZone> zones;
      for (const std::string& h : o.hit) zones.push_back(io::parse_hit_zone(h, *units));
      stats.set_zones(std::move(zones));
      zoned = true;
    }
    if (r.units != *units) {
      throw io::InputError(fmt::format("{}: units \"{}\" differ from \"{}\"", src.where, io::to_string(r.units),
                                       io::to_string(*units)));
    }
    if (stats.samples() == kMaxExactSamples) {
      throw io::InputError(fmt::format("--merge: more than {} samples, the most whose values are kept for exact "
                                       "percentiles (40 bytes a sample)",
                                       kMaxExactSamples));
    }
    stats.add(r);
    if (!r.status) warnings.failed(fmt::format("{}: {}", src.where, r.error));
    take(i);
  }
  shards.next_sample(std::nullopt);
  if (!shards.identity() && stats.samples() > 0) {
    fmt::print(stderr, "traj: warning: --merge: the records carry no run identity (written by an older traj), so "
                       "the files were not checked to be the shards of one run\n");
  }
  std::string out;
  io::SampleStatistics::Head head;
  head.id = shards.identity();
  head.merged = o.merge.size();
  head.shard = false;
  head.units = units.value_or(io::UnitSystem::si);
  head.confidence = o.confidence;
  stats.append_json(out, head);
  write_output(o.output, out);
  return warnings.exit_code();
}

// A block of consecutive samples: the unit of work of a thread, solved
// together (traj/batch.hpp: in SIMD lanes where the scenario allows).
constexpr std::uint64_t kBlock = 256;
// --until checks its rules after every kUntilBlock samples.
constexpr std::uint64_t kUntilBlock = 1000;
struct Draw {
  std::uint64_t first = 0, count = 0;
};
struct Drawn {
  std::string text;  // the block's per-sample records, when --samples-out is given
  std::vector<io::SampleRecord> recs;
  std::vector<std::string> failed;  // the warning line of each invalid draw ("" otherwise)
};

int run(const McOptions& o) {
  std::vector<std::string> inputs = o.input.files;
  inputs.insert(inputs.end(), o.merge.begin(), o.merge.end());
  refuse_overwriting_inputs(o.output, inputs, "-o");
  refuse_overwriting_inputs(o.samples_out, inputs, "--samples-out");
  if (!(o.confidence > 0.0 && o.confidence < 1.0)) {
    throw io::InputError(fmt::format("--confidence {}: expected a probability between 0 and 1 (0.95: 95 %)",
                                     o.confidence));
  }
  if (!o.until.empty() && !o.merge.empty()) {
    throw io::InputError("--until stops a run: it does not apply to --merge (merge the files of a run that stopped)");
  }
  if (!o.until.empty() && !o.shard.empty()) {
    throw io::InputError("--until with --shard: a shard cannot tell when the whole run would stop (run --until "
                         "unsharded, or give the count it stopped at as --samples to the shards)");
  }
  if (!o.merge.empty()) {
    if (!o.input.files.empty() || o.samples > 0) throw io::InputError("--merge takes only per-sample files");
    return merge(o);
  }
  const std::vector<std::string> files = o.input.sources();
  if (files.size() > 1) throw io::InputError("montecarlo takes one scenario file");
  if (o.samples == 0) throw io::InputError("montecarlo: give --samples N (N > 0)");
  std::vector<Uncertain> params;
  for (const std::string& s : o.normal) params.push_back(parse_uncertain(s, true));
  for (const std::string& s : o.uniform) params.push_back(parse_uncertain(s, false));
  std::vector<std::string> paths, what;
  for (const Uncertain& u : params) {
    paths.push_back(u.path);
    what.push_back(u.what);
  }
  const bool lhs = o.sampler == "lhs", sobol = o.sampler == "sobol";
  if (lhs && (o.sensitivity || !o.until.empty())) {
    throw io::InputError(fmt::format("--sampler lhs does not take {}: its strata are those of the whole --samples "
                                     "(a stopped or rearranged run is no Latin hypercube)",
                                     o.sensitivity ? "--sensitivity" : "--until"));
  }
  if (sobol && (o.sensitivity || !o.until.empty())) {
    throw io::InputError(fmt::format("--sampler sobol does not take {}: its points balance over the whole --samples "
                                     "(a stopped or rearranged run loses the balance)",
                                     o.sensitivity ? "--sensitivity" : "--until"));
  }
  if (sobol && params.size() > 1 + io::sobol_direction_numbers().size()) {
    throw io::InputError(fmt::format("--sampler sobol: {} varied inputs, more than the {} dimensions of the built-in "
                                     "direction numbers (data/sobol_joe_kuo.txt)",
                                     params.size(), 1 + io::sobol_direction_numbers().size()));
  }
  if (sobol && o.samples > ScrambledSobol::kMaxPoints) {
    throw io::InputError(fmt::format("--sampler sobol --samples {}: more than the 2^32 points of its direction numbers",
                                     o.samples));
  }
  if (o.sensitivity) {
    if (params.empty()) throw io::InputError("--sensitivity: give the inputs to vary (--vary-normal, --vary-uniform)");
    const char* other = !o.shard.empty()        ? "--shard"
                        : !o.until.empty()      ? "--until"
                        : !o.hit.empty()        ? "--hit"
                        : !o.samples_out.empty() ? "--samples-out"
                                                 : nullptr;
    if (other) throw io::InputError(fmt::format("--sensitivity does not take {}", other));
  }
  // --sensitivity: N (k + 2) evaluations (Saltelli's design).
  const std::uint64_t runs = o.sensitivity ? o.samples * (params.size() + 2) : o.samples;
  if (o.sensitivity && (runs / (params.size() + 2) != o.samples || runs > kMaxExactSamples)) {
    throw io::InputError(fmt::format("--sensitivity --samples {}: {} x ({} inputs + 2) runs, more than the {} kept",
                                     o.samples, o.samples, params.size(), kMaxExactSamples));
  }
  const Shard shard = parse_shard(o.shard);
  const std::uint64_t last = o.sensitivity ? runs : shard.end(o.samples);
  const std::uint64_t count = last - (o.sensitivity ? 0 : shard.begin(o.samples));
  // Percentiles are exact: every sample's values are kept. Refused before the first sample.
  if (count > kMaxExactSamples) {
    throw io::InputError(fmt::format("--samples {}: {} samples in this run, more than the {} whose values are kept "
                                     "for exact percentiles (40 bytes a sample)",
                                     o.samples, count, kMaxExactSamples));
  }
  const io::Varier varier = load_varier(files.empty() ? "" : files[0], o.input, paths, what, "montecarlo");
  for (std::size_t p = 0; p < params.size(); ++p) read_values(params[p], p, varier);
  if (params.empty()) {  // a run, not an error; but every sample is the nominal scenario
    fmt::print(stderr, "traj: warning: --samples {}: no --vary-normal or --vary-uniform, so every sample is the same "
                       "scenario\n", o.samples);
  }
  if (sobol && (o.samples & (o.samples - 1)) != 0) {  // a run, but the points' balance is that of 2^m
    fmt::print(stderr, "traj: warning: --sampler sobol --samples {}: not a power of 2, so the points lose part "
                       "of their balance (the mean converges faster at 2^m samples, e.g. {})\n",
               o.samples, std::uint64_t{1} << std::bit_width(o.samples - 1));
  }
  const io::Scenario& base = varier.base();
  std::vector<io::StopRule> rules;
  for (const std::string& u : o.until) rules.push_back(io::parse_stop_rule(u, base.units));
  std::vector<io::HitZone> zones;
  for (const std::string& h : o.hit) {
    zones.push_back(io::parse_hit_zone(h, base.units));
    if (zones.back().target && !base.problem.target.distance) {
      throw io::InputError(fmt::format("--hit {}: the scenario has no target plane (give target.distance)", h));
    }
  }
  io::RunIdentity id;
  id.name = base.name;
  id.digest = varier.digest();
  id.seed = o.seed;
  for (const Uncertain& u : params) io::append_vary_identity(id.vary, u.path, u.normal, u.a, u.b);
  // Another design: other samples (the default's identity is as before).
  if (lhs || sobol) id.vary = o.sampler + ":" + id.vary;
  std::optional<LatinHypercube> hypercube;
  if (lhs) hypercube.emplace(o.seed, o.samples, params.size());
  std::optional<ScrambledSobol> points;
  if (sobol) points.emplace(io::sobol_direction_numbers(), params.size(), o.seed);
  id.samples = o.samples;
  id.shard_k = shard.k;
  id.shard_m = shard.m;
  const bool json_samples = o.samples_format == "json";
  // Both outputs open before any sample is drawn: an unwritable -o fails
  // (exit 3) before the samples file is written.
  Output stats_out(o.output);
  std::optional<Output> samples_out;
  if (!o.samples_out.empty()) {
    samples_out.emplace(o.samples_out);
    if (!json_samples && shard.k == 0) samples_out->write(io::sample_csv_header(paths));
  }

  std::uint64_t next = o.sensitivity ? 0 : shard.begin(o.samples), end = last;  // the samples [next, end) to draw
  auto produce = [&](Draw& d) {
    if (next >= end) return false;
    d.first = next;
    d.count = std::min(kBlock, end - next);
    next += d.count;
    return true;
  };
  Warnings warnings("samples");
  warnings.settings(base);
  auto work = [&](const Draw& d, Drawn& out) {
    thread_local std::vector<io::Scenario> scen;
    thread_local std::vector<const Problem*> problems;  // each sample's, or null for an invalid draw
    thread_local std::vector<std::optional<Summary>> sums;
    const auto n = static_cast<std::size_t>(d.count);
    scen.resize(n);
    out.recs.resize(n);
    out.failed.assign(n, std::string());
    problems.assign(n, nullptr);
    for (std::size_t k = 0; k < n; ++k) {
      io::SampleRecord& r = out.recs[k];
      r.sample = d.first + k;
      r.units = base.units;
      r.values.resize(params.size());
      for (std::size_t p = 0; p < params.size(); ++p) {
        // The plain run: parameter p of sample i from (seed, i, p). --sensitivity: evaluation
        // e is row j = e % N of matrix e / N (A, B, AB_0, ...); A's rows are the plain run's
        // samples, B's draw parameter p as parameter k + p, and AB_i takes column i from B.
        std::uint64_t row = r.sample, stream = p;
        if (o.sensitivity) {
          const std::uint64_t m = r.sample / o.samples;
          row = r.sample % o.samples;
          if (m == 1 || m == 2 + p) stream = params.size() + p;
        }
        const Uncertain& u = params[p];
        if (hypercube || points) {  // the inverse CDF of the sample's stratified uniform or Sobol' point
          const double q = hypercube ? hypercube->uniform(r.sample, p) : points->uniform(r.sample, p);
          r.values[p] = u.normal ? u.a + u.b * normal_quantile(q) : u.a + (u.b - u.a) * q;
          continue;
        }
        r.values[p] = u.normal ? u.a + u.b * counter_normal(o.seed, row, stream)
                               : u.a + (u.b - u.a) * (counter_uniform(o.seed, row, 2 * stream) - 0x1.0p-53);
      }
      r.error.clear();
      try {
        varier.apply(r.values, scen[k]);
        problems[k] = &scen[k].problem;
      } catch (const io::InputError& e) {
        r.status.reset();
        r.error = fmt::format("sample {}: {}", r.sample, e.what());
        out.failed[k] = fmt::format("sample {} ({}): {}", r.sample, describe_values(paths, r.values), e.what());
      }
    }
    sums.resize(n);
    solve_batch(problems, sums);
    for (std::size_t k = 0; k < n; ++k) {
      if (!sums[k]) continue;  // an invalid draw: its error record is written
      const io::Scenario& sc = scen[k];
      const Summary& sum = *sums[k];
      io::SampleRecord& r = out.recs[k];
      warnings.result(sc, sum);
      io::set_sample_result(r, sc, sum);
    }
    out.text.clear();
    if (samples_out && rules.empty()) {  // --until writes them once it knows the run's N
      for (const io::SampleRecord& r : out.recs) {
        if (json_samples) {
          io::append_sample_json(out.text, r, paths, id);
        } else {
          io::append_sample_csv(out.text, r, paths, id);
        }
      }
    }
  };
  io::SampleStatistics stats(count);
  stats.set_zones(zones);
  Progress progress(static_cast<std::size_t>(count));
  std::vector<io::SampleRecord> held;  // --until with --samples-out: the records, until N is known
  std::vector<io::SampleRecord> evaluations;  // --sensitivity's, in order
  auto consume = [&](Drawn& d) {  // in sample order, so the lines shown are the first failures
    if (o.sensitivity) {
      for (std::size_t k = 0; k < d.recs.size(); ++k) {
        if (!d.failed[k].empty()) warnings.failed(d.failed[k]);
        progress.tick();
      }
      evaluations.insert(evaluations.end(), std::make_move_iterator(d.recs.begin()),
                         std::make_move_iterator(d.recs.end()));
      return;
    }
    for (std::size_t k = 0; k < d.recs.size(); ++k) {
      if (!d.failed[k].empty()) warnings.failed(d.failed[k]);
      progress.tick();
      stats.add(d.recs[k]);
    }
    if (!samples_out) return;
    if (rules.empty()) {
      samples_out->write(d.text);
    } else {
      held.insert(held.end(), std::make_move_iterator(d.recs.begin()), std::make_move_iterator(d.recs.end()));
    }
  };
  const unsigned jobs = resolve_jobs(o.jobs);
  bool answered = true;
  if (rules.empty()) {
    ordered_parallel<Draw, Drawn>(jobs, produce, work, consume);
  } else {
    // Fixed blocks of kUntilBlock samples from sample 0: the rules are checked at their ends
    // only, so a seed stops at the same count with any -j on any machine.
    answered = false;
    while (!answered && next < last) {
      end = std::min(last, next + kUntilBlock);
      // A chunk per draw: the block's four draws of kBlock samples spread over the threads.
      ordered_parallel<Draw, Drawn>(jobs, produce, work, consume, 1);
      answered = std::all_of(rules.begin(), rules.end(), [&](const io::StopRule& r) {
        return stats.halfwidth(r, o.confidence) <= r.halfwidth;
      });
    }
  }
  progress.finish();
  if (o.sensitivity) {
    std::string text;
    io::append_sensitivity_json(text, id, base.units, o.confidence, paths, evaluations, o.samples);
    stats_out.write(text);
    stats_out.commit();
    std::size_t failed = 0;
    for (const io::SampleRecord& r : evaluations) failed += !r.status;
    return warnings.exit_code(failed);
  }
  if (!rules.empty()) {
    id.samples = stats.samples();  // the run's N is the count it stopped at: a --samples N run's
    for (const io::StopRule& r : rules) {
      const double h = stats.halfwidth(r, o.confidence);
      if (h <= r.halfwidth) continue;
      fmt::print(stderr, "traj: warning: --until {}: the half-width is {} {} after the maximum {} samples "
                         "(--samples), not <= {} {}\n",
                 r.text, std::isfinite(h) ? fmt::format("{:.4g}", h) : std::string("undefined"), r.unit,
                 stats.samples(), fmt::format("{:.4g}", r.halfwidth), r.unit);
    }
    std::string text;
    for (const io::SampleRecord& r : held) {
      if (json_samples) {
        io::append_sample_json(text, r, paths, id);
      } else {
        io::append_sample_csv(text, r, paths, id);
      }
    }
    if (samples_out) samples_out->write(text);
  }

  std::string out;
  io::SampleStatistics::Head head;
  head.id = id;
  head.units = base.units;
  head.confidence = o.confidence;
  if (!rules.empty()) head.max_samples = o.samples;
  stats.append_json(out, head);
  stats_out.write(out);
  if (samples_out) samples_out->commit();
  stats_out.commit();
  if (!answered) return 5;  // the intervals asked for are not there: the warning lines above
  return warnings.exit_code(stats.failed());
}

}  // namespace

Action setup_montecarlo(Command& app) {
  auto* sub = app.add_subcommand("montecarlo", "Dispersion statistics under uncertain inputs (normal, uniform)");
  auto opt = std::make_shared<McOptions>();
  opt->input.add_options(*sub, ScenarioInput::kOneToVary);
  sub->add_option("--samples", opt->samples, "Number of samples N (the whole run; a shard computes its share)")
      ->check(whole_number(1, UINT64_MAX));
  sub->add_option("--seed", opt->seed, "Seed: sample i depends only on (seed, i)")->check(whole_number(0, UINT64_MAX));
  sub->add_option("--vary-normal", opt->normal, "key.path=mean,sd (scenario units; repeatable)")
      ->type_name("KEY=M,SD")
      ->allow_extra_args(false);
  sub->add_option("--vary-uniform", opt->uniform, "key.path=low,high (scenario units; repeatable)")
      ->type_name("KEY=LO,HI")
      ->allow_extra_args(false);
  add_shard_option(*sub, opt->shard, "samples");
  add_output_option(*sub, opt->samples_out, "Write one record per sample (default: none)", "--samples-out");
  sub->add_option("--samples-format", opt->samples_format, "json (JSON Lines, mergeable; default) or csv")
      ->check(one_of({"json", "csv"}));
  sub->add_option("--merge", opt->merge, "Statistics of per-sample JSON Lines files (the shards of one run, checked) instead of a run")
      ->type_name("FILES");
  sub->add_option("--confidence", opt->confidence,
                  "Confidence of every statistic's interval (default 0.95): mean (Student t), stddev (chi-square), "
                  "percentiles (order statistics), ellipse axes (normal theory)")
      ->type_name("C");
  sub->add_option("--hit", opt->hit,
                  "Fraction of the samples in a zone, with its Wilson interval: target.circle=R, target.rect=W,H, "
                  "ground.circle=R[@X,Z], ground.polygon=X,Z;X,Z;X,Z... (repeatable)")
      ->type_name("ZONE")
      ->allow_extra_args(false);
  sub->add_option("--sampler", opt->sampler,
                  "random (independent draws; default), lhs (Latin hypercube over the whole --samples) or sobol "
                  "(Sobol' points, Joe & Kuo's direction numbers, linear matrix scramble and digital shift from "
                  "--seed; at most 64 varied inputs)")
      ->check(one_of({"random", "lhs", "sobol"}));
  sub->add_flag("--sensitivity", opt->sensitivity,
               "Sobol' indices of each varied input for each figure (Saltelli's design, N (k + 2) runs; Jansen "
               "estimators; bootstrap intervals)");
  sub->add_option("--until", opt->until,
                  "FIGURE.STAT=HALFWIDTH: draw blocks of 1000 samples until this interval is narrower (repeatable; "
                  "--samples is then the maximum; exit 5 if reached first)")
      ->type_name("STAT=H")
      ->allow_extra_args(false);
  add_output_option(*sub, opt->output, "Write the statistics");
  add_jobs_option(*sub, opt->jobs);
  add_precision_option(*sub);
  add_pretty_option(*sub);
  return [sub, opt]() { return sub->parsed() ? run(*opt) : -1; };
}

}  // namespace traj::cli
