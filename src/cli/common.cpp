#include "common.hpp"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

#include <unistd.h>

#include <fmt/format.h>

#include "traj/io/batch.hpp"
#include "traj/io/error.hpp"
#include "traj/io/limits.hpp"
#include "usage.hpp"

namespace traj::cli {

void ScenarioInput::add_options(Command& app, Takes takes) {
  const char* what = takes == kBatch ? "Scenario files (JSON object, array or JSON Lines)"
                     : takes == kOne ? "One scenario (a JSON object, or JSON Lines or an array holding one)"
                                     : "One scenario file (a JSON object, or one JSON Lines line)";
  app.add_option("scenarios", files, fmt::format("{}; '-' reads stdin, as does no file when stdin is not a terminal", what));
  app.add_option("--set", sets, "Override a scenario value: key.path=value (repeatable)")->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one value per --set, so in "--set k=v -" the "-" stays positional
  // The names map to the enum; nothing else is accepted (CheckedTransformer would also take "0", "1", "2").
  static const std::pair<const char*, SolverChoice> kNames[] = {
      {"auto", SolverChoice::automatic}, {"analytic", SolverChoice::analytic}, {"numeric", SolverChoice::numeric}};
  const Check names = one_of({"auto", "analytic", "numeric"});
  Check to_enum{
      [names](std::string& text) -> std::string {
        if (std::string why = names.test(text); !why.empty()) return why;
        for (const auto& [name, value] : kNames) {
          if (text == name) text = std::to_string(static_cast<int>(value));
        }
        return {};
      },
      names.description};
  app.add_option("--solver", solver, "auto (closed form when it applies), analytic or numeric")->transform(to_enum);
}

std::vector<std::string> ScenarioInput::sources() const {
  if (!files.empty() || !sets.empty()) return files;
  constexpr const char* kHow = "give a file, '-' for stdin, or --set key=value";
  if (isatty(STDIN_FILENO)) throw io::InputError(fmt::format("no scenario: {}", kHow));
  // A pipe or a file on stdin: read as '-' would be, unless there is nothing in it
  // (a script's </dev/null): then the usage error as with a terminal.
  const int c = std::getc(stdin);
  if (c == EOF) throw io::InputError(fmt::format("no scenario: stdin is empty ({})", kHow));
  std::ungetc(c, stdin);
  return {"-"};
}

std::vector<io::Override> ScenarioInput::overrides() const {
  std::vector<io::Override> out;
  for (const std::string& s : sets) out.push_back(io::parse_override(s));
  if (solver != SolverChoice::automatic) {
    out.push_back(io::Override{"solver.numeric", solver == SolverChoice::numeric ? "true" : "false"});
  }
  return out;
}

std::vector<io::Scenario> ScenarioInput::load() const {
  const std::vector<io::Override> overrides = this->overrides();
  const std::vector<std::string> paths = sources();
  std::vector<io::Scenario> all;
  if (paths.empty()) all = io::parse_scenarios("{}", io::SourceInfo{"--set", ""}, overrides);
  // Each file as traj summary reads it: one object, an array, or JSON Lines.
  std::vector<io::BatchEntry> entries;
  for (const std::string& f : paths) {
    io::DocumentReader reader(f);
    std::vector<io::Document> docs(1);
    while (reader.next(docs.back())) docs.emplace_back();
    docs.pop_back();
    // A file of one line is one document, named as the file (not "FILE:1").
    if (docs.size() == 1) docs[0].line = 0;
    for (const io::Document& d : docs) {
      entries.clear();
      io::parse_document_entries(d, overrides, entries);
      for (io::BatchEntry& e : entries) {
        if (!e.scenario) throw io::InputError(e.error, e.unreadable_file);
        all.push_back(std::move(*e.scenario));
      }
    }
  }
  for (const io::Scenario& s : all) {
    if (solver == SolverChoice::analytic && !closed_form_applies(s.problem)) {
      throw io::InputError(fmt::format("{}: --solver analytic: the closed form does not apply ({})", s.source,
                                       closed_form_blocker(s.problem)));
    }
  }
  return all;
}

void require_one_scenario(const std::vector<io::Scenario>& scenarios, const char* command) {
  if (scenarios.size() == 1) return;
  throw io::InputError(fmt::format("{} takes one scenario, got {} (a batch: run {} once per scenario)", command,
                                   scenarios.size(), command));
}

SolveOptions ScenarioInput::options_for(const io::Scenario& s, double interval_override) const {
  SolveOptions o;
  o.interval = interval_override > 0.0 ? interval_override : (s.interval > 0.0 ? s.interval : io::default_interval(s));
  return o;
}

Warnings::~Warnings() {
  if (settings_ > kShown) std::fprintf(stderr, "traj: warning: %zu more settings with no effect\n", settings_ - kShown);
  if (incomplete_ > kShown) std::fprintf(stderr, "traj: warning: %zu more incomplete runs\n", incomplete_ - kShown);
  if (unreached_ > kShown) {
    std::fprintf(stderr, "traj: warning: %zu more runs that never reach the target plane\n", unreached_ - kShown);
  }
  if (failed_ > kShown) std::fprintf(stderr, "traj: warning: %zu more failed %s\n", failed_ - kShown, items_.c_str());
  if (at_launch_ > kShown) std::fprintf(stderr, "traj: warning: %zu more flights that end at launch\n", at_launch_ - kShown);
}

void Warnings::line(std::size_t& count, const std::string& text) {
  const std::lock_guard<std::mutex> lock(m_);
  if (++count <= kShown) std::fprintf(stderr, "traj: warning: %s\n", io::one_line(text).c_str());
}

void Warnings::settings(const io::Scenario& s) {
  for (const std::string& w : s.warnings) line(settings_, fmt::format("{}: {}", s.source, w));
}

bool Warnings::result(const io::Scenario& s, const Summary& sum) {
  // A recovery device whose trigger never came (an altitude above the apogee, a
  // time after the landing), an upper stage that never ignited (the flight
  // ended first): the flight is still the answer, landing without it.
  for (const FlightEvent& e : sum.events) {
    if (e.point) continue;
    const bool device = e.name.starts_with("deploy:");
    line(settings_, fmt::format("{}: {}: {} never happened ({})", s.source, s.name, e.name,
                                device ? "the device did not deploy" : "the flight ended first"));
  }
  // A tracked spent stage whose own run stopped before it landed: its landing was asked for.
  if (sum.rocket) {
    for (const SpentStage& sp : sum.rocket->spent_stages) {
      if (sp.landing) continue;
      line(incomplete_, fmt::format("{}: {}: incomplete: spent stage {} did not land ({})", s.source, s.name, sp.stage,
                                    to_string(sp.status)));
      return true;
    }
  }
  if (const std::optional<std::string> why = io::incomplete_reason(s, sum)) {
    line(incomplete_, fmt::format("{}: {}: incomplete ({}): {}", s.source, s.name, to_string(sum.status), *why));
    return true;
  }
  if (const std::optional<std::string> why = io::unreached_reason(s, sum)) {
    line(unreached_, fmt::format("{}: {}: {}", s.source, s.name, *why));
    return true;
  }
  if (const std::optional<std::string> why = io::launch_end_reason(s, sum)) {
    line(at_launch_, fmt::format("{}: {}: {}", s.source, s.name, *why));
  }
  return false;
}

void Warnings::incomplete(const io::Scenario& s, const std::string& why) {
  line(incomplete_, fmt::format("{}: {}: incomplete: {}", s.source, s.name, why));
}

std::size_t Warnings::incomplete() const {
  const std::lock_guard<std::mutex> lock(m_);
  return incomplete_;
}

void Warnings::failed(const std::string& text) { line(failed_, text); }

int Warnings::exit_code(std::size_t failed) const {
  const std::lock_guard<std::mutex> lock(m_);
  if (failed > 0 || failed_ > 0) return kSomeFailed;
  if (incomplete_ > 0) return kIncomplete;
  return unreached_ > 0 ? kNoSolution : kOk;
}

namespace {
constexpr std::uint64_t kMaxShards = std::uint64_t{1} << 32;

std::uint64_t block_edge(std::uint64_t n, std::uint64_t k, std::uint64_t m) {
  // floor(n k / m) without overflow: m <= 2^32 (parse_shard), so (n mod m) k < 2^64.
  return n / m * k + n % m * k / m;
}

// A whole number from the environment variable `name`; nullopt when unset.
std::optional<std::uint64_t> env_number(const char* name) {
  const char* v = std::getenv(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  const std::uint64_t x = std::strtoull(v, &end, 10);
  if (!*v || *end || *v == '-') throw io::InputError(fmt::format("--shard auto: {}=\"{}\" is not a whole number", name, io::clip(v)));
  return x;
}

Shard auto_shard() {
  const char* id_name = "SLURM_ARRAY_TASK_ID";
  const char* count_name = "SLURM_ARRAY_TASK_COUNT";
  std::optional<std::uint64_t> id = env_number(id_name), count, min, step;
  if (id) {
    count = env_number(count_name);
    min = env_number("SLURM_ARRAY_TASK_MIN");
    step = env_number("SLURM_ARRAY_TASK_STEP");
  } else {
    id_name = "JOB_COMPLETION_INDEX";
    count_name = "JOB_COMPLETIONS";
    id = env_number(id_name);
    if (id) count = env_number(count_name);
  }
  if (!id) {
    throw io::InputError("--shard auto: no shard in the environment: set SLURM_ARRAY_TASK_ID and "
                         "SLURM_ARRAY_TASK_COUNT (a Slurm array) or JOB_COMPLETION_INDEX and JOB_COMPLETIONS "
                         "(a Kubernetes indexed job)");
  }
  if (!count) throw io::InputError(fmt::format("--shard auto: {} is set but {} is not", id_name, count_name));
  const std::uint64_t lo = min.value_or(0), by = step.value_or(1);
  Shard s;
  s.m = *count;
  if (s.m == 0 || s.m > kMaxShards) {
    throw io::InputError(fmt::format("--shard auto: {}={}: expected 1 to 2^32 tasks", count_name, s.m));
  }
  if (by == 0 || *id < lo || (*id - lo) % by != 0 || (*id - lo) / by >= s.m) {
    throw io::InputError(fmt::format("--shard auto: task {} is not one of the {} tasks from {} by {} ({}, {})", *id, s.m,
                                     lo, by, id_name, count_name));
  }
  s.k = (*id - lo) / by;
  return s;
}
}  // namespace

std::uint64_t Shard::begin(std::uint64_t n) const { return block_edge(n, k, m); }
std::uint64_t Shard::end(std::uint64_t n) const { return block_edge(n, k + 1, m); }
std::string Shard::text() const { return fmt::format("{}/{}", k, m); }

Shard parse_shard(const std::string& text) {
  if (text.empty()) return {};
  if (text == "auto") return auto_shard();
  const std::size_t slash = text.find('/');
  Shard s;
  char* e1 = nullptr;
  char* e2 = nullptr;
  const std::string a = text.substr(0, slash), b = slash == std::string::npos ? "" : text.substr(slash + 1);
  s.k = std::strtoull(a.c_str(), &e1, 10);
  s.m = std::strtoull(b.c_str(), &e2, 10);
  if (a.empty() || b.empty() || *e1 || *e2 || a[0] == '-' || b[0] == '-' || s.m == 0 || s.m > kMaxShards || s.k >= s.m) {
    throw io::InputError(fmt::format("--shard {}: expected K/M with 0 <= K < M <= 2^32, or auto", io::clip(text)));
  }
  return s;
}

void add_shard_option(Command& app, std::string& shard, const char* items) {
  app.add_option("--shard", shard,
                 fmt::format("K/M: only the K-th of M contiguous blocks of the {} (CSV header in shard 0 only), "
                             "so the shards' outputs concatenated in K order are the whole run's; auto: K and M "
                             "from a Slurm array or Kubernetes indexed job",
                             items))
      ->type_name("K/M|auto");
}

}  // namespace traj::cli
