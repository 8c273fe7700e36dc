#pragma once
// What the subcommands share: scenario inputs, output destinations, exit codes.
#include <cstdint>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "command_line.hpp"
#include "traj/io/scenario.hpp"
#include "traj/solve.hpp"

namespace traj::cli {

// Documented in docs/scenario-format.md "Exit codes and warnings" (usage errors, usage.cpp, are 2 as well).
enum ExitCode : int { kOk = 0, kInternal = 1, kInvalidInput = 2, kIoError = 3, kSomeFailed = 4, kIncomplete = 5,
                     kNoSolution = 6 };

// Warning lines on stderr: settings that cannot act (Scenario::warnings),
// runs that ended before the answer (io::incomplete_reason), runs whose
// target plane is never reached (io::unreached_reason) and items of a sweep
// or Monte Carlo run that failed (failed()), one line each, the first kShown
// of each kind and then a count. Thread-safe.
class Warnings {
 public:
  static constexpr std::size_t kShown = 10;
  // `items` names what failed() counts in the closing count ("samples": "3 more failed samples").
  explicit Warnings(std::string items = "entries") : items_(std::move(items)) {}
  ~Warnings();  // prints the counts of lines not shown
  void settings(const io::Scenario& s);
  // Returns true when the run has no answer: incomplete, or the target plane is never reached
  // (it is counted and reported).
  bool result(const io::Scenario& s, const Summary& sum);
  // Another reason the answer is incomplete (a range table short of --to): counted and reported.
  void incomplete(const io::Scenario& s, const std::string& why);
  std::size_t incomplete() const;
  // An item with no result (an invalid grid point or Monte Carlo draw): `text`
  // says which and why ("sample 3 (launch.angle=91.2): ..."). Counted and reported.
  void failed(const std::string& text);
  // 4 when some entries failed (`failed`, or failed() was called), else 5 when
  // some runs were incomplete, else 6 when some never reached the target plane, else 0.
  int exit_code(std::size_t failed = 0) const;

 private:
  void line(std::size_t& count, const std::string& text);
  mutable std::mutex m_;
  std::string items_;
  std::size_t settings_ = 0, incomplete_ = 0, unreached_ = 0, failed_ = 0, at_launch_ = 0;
};

// table's and aim's one scenario: an InputError naming `command` for a batch of several.
void require_one_scenario(const std::vector<io::Scenario>& scenarios, const char* command);

// --shard K/M (sweep, montecarlo): this process computes the K-th of M
// contiguous blocks of the run's items [begin, end), so the shards' outputs
// concatenated in K order are the single run's. "auto" reads K and M from a
// Slurm array (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_COUNT)
// or a Kubernetes indexed job (JOB_COMPLETION_INDEX, JOB_COMPLETIONS).
struct Shard {
  std::uint64_t k = 0, m = 1;
  std::uint64_t begin(std::uint64_t n) const;
  std::uint64_t end(std::uint64_t n) const;
  std::string text() const;  // "K/M"
};
Shard parse_shard(const std::string& text);
void add_shard_option(Command& app, std::string& shard, const char* items);

// --solver: which solver answers. On the command line: auto, analytic, numeric.
enum class SolverChoice {
  automatic,  // the closed form when it applies (and the scenario does not ask for the integrator)
  analytic,   // the closed form; an error when it does not apply
  numeric,    // the integrator, always
};

// Scenario sources shared by run, summary, ...: files, '-', --set, --solver.
struct ScenarioInput {
  std::vector<std::string> files;
  std::vector<std::string> sets;
  SolverChoice solver = SolverChoice::automatic;

  // What the positional files may hold, for --help: a batch (run, summary, plot), one
  // scenario (table, aim: a file of JSON Lines or an array holding one), or one scenario
  // object to vary (sweep, montecarlo).
  enum Takes { kBatch, kOne, kOneToVary };
  void add_options(Command& app, Takes takes = kBatch);
  // The files to read: those given; with none (and no --set) "-" when stdin is not a
  // terminal, as if '-' were given. Throws InputError ("no scenario: ...") when there is
  // nothing to read: no file, no --set, and stdin a terminal or empty.
  std::vector<std::string> sources() const;
  // The --set overrides in order, then --solver's: numeric and analytic are
  // solver.numeric true and false (the scenario's problem then says which
  // solver runs, SolverDef::force_numeric, for every point varied from it too).
  std::vector<io::Override> overrides() const;
  // Loads and validates everything before any output is written.
  std::vector<io::Scenario> load() const;
  // The output interval: the override when > 0, else the scenario's, else its default.
  SolveOptions options_for(const io::Scenario& s, double interval_override) const;
};

}  // namespace traj::cli
