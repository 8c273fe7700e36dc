// traj montecarlo: dispersion of range, lateral offset, apex, time of flight and
// impact speed under uncertain inputs (--vary-normal, --vary-uniform).
// Sample i draws from (seed, i, parameter) only, so shards (--shard K/M, a
// block of the samples each) compute exactly the samples of the single run, and --merge of their
// per-sample files reproduces the single run's statistics bit for bit
// (statistics are computed in sample order from the values as printed).
#include <algorithm>
#include <cmath>
#include <memory>
#include <functional>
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
#include "traj/io/writers.hpp"
#include "traj/batch.hpp"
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
  std::string where;      // its file:line
  bool any = false;

  // Reads the next record into head; false at the end of the file.
  bool next() {
    io::Document d;
    if (!reader.next(d)) return false;
    where = d.line > 0 ? fmt::format("{}:{}", file, d.line) : file;
    const std::uint64_t last = head.sample;
    head = io::parse_sample_json(d.text, where);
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

// --merge: the files' records merged by sample index (each file is in
// sample order), so the statistics see the samples in the single run's
// order, in constant memory but for the values kept for the percentiles.
int merge(const McOptions& o) {
  std::vector<std::unique_ptr<MergeSource>> sources;
  for (const std::string& f : o.merge) sources.push_back(std::make_unique<MergeSource>(f));
  using Entry = std::pair<std::uint64_t, std::size_t>;  // (sample, source)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heads;
  for (std::size_t i = 0; i < sources.size(); ++i)
    if (sources[i]->next()) heads.emplace(sources[i]->head.sample, i);
  io::SampleStatistics stats;
  Warnings warnings("samples");  // the error records, as the single run reports them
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
    if (!units) units = r.units;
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
    if (src.next()) heads.emplace(src.head.sample, i);
  }
  std::string out;
  io::SampleStatistics::Head head;
  head.merged = o.merge.size();
  head.units = units.value_or(io::UnitSystem::si);
  stats.append_json(out, head);
  write_output(o.output, out);
  return warnings.exit_code();
}

// A block of consecutive samples: the unit of work of a thread, solved
// together (traj/batch.hpp: in SIMD lanes where the scenario allows).
constexpr std::uint64_t kBlock = 256;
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
  const Shard shard = parse_shard(o.shard);
  const std::uint64_t last = shard.end(o.samples);
  const std::uint64_t count = last - shard.begin(o.samples);
  // Percentiles are exact: every sample's values are kept. Refused before the first sample.
  if (count > kMaxExactSamples) {
    throw io::InputError(fmt::format("--samples {}: {} samples in this run, more than the {} whose values are kept "
                                     "for exact percentiles (40 bytes a sample)",
                                     o.samples, count, kMaxExactSamples));
  }
  const io::Varier varier = load_varier(files.empty() ? "" : files[0], o.input, paths, what);
  for (std::size_t p = 0; p < params.size(); ++p) read_values(params[p], p, varier);
  if (params.empty()) {  // a run, not an error; but every sample is the nominal scenario
    fmt::print(stderr, "traj: warning: --samples {}: no --vary-normal or --vary-uniform, so every sample is the same "
                       "scenario\n", o.samples);
  }
  const io::Scenario& base = varier.base();
  const bool json_samples = o.samples_format == "json";
  // Both outputs open before any sample is drawn: an unwritable -o fails
  // (exit 3) before the samples file is written.
  Output stats_out(o.output);
  std::optional<Output> samples_out;
  if (!o.samples_out.empty()) {
    samples_out.emplace(o.samples_out);
    if (!json_samples && shard.k == 0) samples_out->write(io::sample_csv_header(paths));
  }

  std::uint64_t next = shard.begin(o.samples);
  auto produce = [&](Draw& d) {
    if (next >= last) return false;
    d.first = next;
    d.count = std::min(kBlock, last - next);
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
        const Uncertain& u = params[p];
        r.values[p] = u.normal ? u.a + u.b * counter_normal(o.seed, r.sample, p)
                               : u.a + (u.b - u.a) * (counter_uniform(o.seed, r.sample, 2 * p) - 0x1.0p-53);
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
    if (samples_out) {
      for (const io::SampleRecord& r : out.recs) {
        if (json_samples) {
          io::append_sample_json(out.text, r, paths);
        } else {
          io::append_sample_csv(out.text, r, paths);
        }
      }
    }
  };
  io::SampleStatistics stats(count);
  Progress progress(static_cast<std::size_t>(count));
  auto consume = [&](Drawn& d) {  // in sample order, so the lines shown are the first failures
    for (std::size_t k = 0; k < d.recs.size(); ++k) {
      if (!d.failed[k].empty()) warnings.failed(d.failed[k]);
      progress.tick();
      stats.add(d.recs[k]);
    }
    if (samples_out) samples_out->write(d.text);
  };
  ordered_parallel<Draw, Drawn>(resolve_jobs(o.jobs), produce, work, consume);
  progress.finish();

  std::string out;
  io::SampleStatistics::Head head;
  head.name = base.name;
  head.units = base.units;
  head.seed = o.seed;
  head.shard = shard.text();
  stats.append_json(out, head);
  stats_out.write(out);
  if (samples_out) samples_out->commit();
  stats_out.commit();
  return warnings.exit_code(stats.failed());
}

}  // namespace

Action setup_montecarlo(Command& app) {
  auto* sub = app.add_subcommand("montecarlo", "Dispersion statistics under uncertain inputs (normal, uniform)");
  auto opt = std::make_shared<McOptions>();
  opt->input.add_options(*sub);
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
  sub->add_option("--merge", opt->merge, "Statistics of per-sample JSON Lines files (shards) instead of a run")
      ->type_name("FILES");
  add_output_option(*sub, opt->output, "Write the statistics");
  add_jobs_option(*sub, opt->jobs);
  add_precision_option(*sub);
  add_pretty_option(*sub);
  return [sub, opt]() { return sub->parsed() ? run(*opt) : -1; };
}

}  // namespace traj::cli
