// traj summary: range, apex, time of flight, impact ... one record per
// scenario, for any number of scenarios: files, arrays, JSON Lines on stdin.
// Scenarios run in parallel (-j), results come out in input order as they
// are ready, and a bad scenario is an error record in place (exit 4).
#include <cstdio>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "parallel.hpp"
#include "progress.hpp"
#include "usage.hpp"
#include "traj/io/batch.hpp"
#include "traj/io/error.hpp"
#include "traj/io/writers.hpp"
#include "traj/batch.hpp"

namespace traj::cli {

namespace {
struct SummaryOptions {
  ScenarioInput input;
  std::string format = "json";
  std::string output;
  unsigned jobs = 0;
  bool header_units = false;
};

// A thread's unit of work: documents read one after another, solved
// together (traj/batch.hpp: in SIMD lanes where the scenarios allow).
// JSON Lines gather up to kBatch lines that are already there (64: eight
// passes of the lanes, and output small enough to stay off mmap)
// (DocumentReader::more_ready), so a stream is never held back for more.
constexpr std::size_t kBatch = 64;
struct Batch {
  std::vector<io::Document> docs;
};

struct Result {
  std::string text;        // output lines for the documents
  std::size_t records = 0; // scenarios (and error records) in it
  std::size_t failed = 0;
  bool from_array = false;
  std::string first_error;
  bool first_unreadable = false;  // first_error is a file the scenario names that could not be read
  std::vector<io::UnitSystem> units;  // of each summary in it, for --header-units
};

int run(const SummaryOptions& o) {
  refuse_overwriting_inputs(o.output, o.input.files, "-o");
  const std::vector<io::Override> overrides = o.input.overrides();
  const std::vector<std::string> files = o.input.sources();
  const bool csv = o.format == "csv";
  (void)header_units(o.header_units, o.format, {});  // --header-units with --format json: the usage error
  // Unreadable files fail before any output (exit 3), not in the middle of the stream.
  for (const std::string& f : files) {
    if (f != "-") io::DocumentReader check(f);
  }
  Output out(o.output);

  // Sources one after another; only --set: a single "{}" scenario.
  std::size_t next_file = 0;
  std::unique_ptr<io::DocumentReader> reader;
  bool set_only = files.empty();
  auto produce = [&](Batch& b) {
    b.docs.resize(1);
    if (set_only) {
      set_only = false;
      b.docs[0] = io::Document{"{}", "--set", "", 0, 0};
      return true;
    }
    for (;;) {
      if (!reader) {
        if (next_file == files.size()) return false;
        reader = std::make_unique<io::DocumentReader>(files[next_file++]);
      }
      if (reader->next(b.docs[0])) break;
      reader.reset();
    }
    while (b.docs.size() < kBatch && reader->more_ready()) {
      b.docs.emplace_back();
      if (!reader->next(b.docs.back())) {
        b.docs.pop_back();
        break;
      }
    }
    return true;
  };
  Warnings warnings;
  auto work = [&](const Batch& b, Result& r) {
    thread_local std::vector<io::BatchEntry> entries;
    thread_local std::vector<std::size_t> doc_of;  // each entry's document
    thread_local std::vector<const Problem*> problems;  // each entry's, or null for an invalid one
    thread_local std::vector<std::optional<Summary>> sums;
    entries.clear();
    doc_of.clear();
    r.text.clear();
    r.records = r.failed = 0;
    r.from_array = false;
    r.first_error.clear();
    r.first_unreadable = false;
    r.units.clear();
    for (std::size_t k = 0; k < b.docs.size(); ++k) {
      io::parse_document_entries(b.docs[k], overrides, entries);
      doc_of.resize(entries.size(), k);
    }
    r.text.reserve(entries.size() * 2048);  // a JSON summary is ~1.7 kB: no regrowth while the batch is written
    problems.assign(entries.size(), nullptr);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      io::BatchEntry& e = entries[i];
      if (e.scenario && o.input.solver == SolverChoice::analytic && !closed_form_applies(e.scenario->problem)) {
        e.error = fmt::format("{}: --solver analytic: the closed form does not apply ({})", e.scenario->source,
                              closed_form_blocker(e.scenario->problem));
        e.scenario.reset();
      }
      if (e.scenario) problems[i] = &e.scenario->problem;
    }
    sums.resize(entries.size());
    solve_batch(problems, sums);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      io::BatchEntry& e = entries[i];
      ++r.records;
      r.from_array = r.from_array || e.from_array;
      if (e.scenario) {
        const Summary& sum = *sums[i];
        warnings.settings(*e.scenario);
        warnings.result(*e.scenario, sum);
        r.units.push_back(e.scenario->units);
        if (csv) {
          io::append_summary_csv(r.text, *e.scenario, sum);
        } else {
          io::append_summary_json(r.text, *e.scenario, sum);
        }
      } else {
        ++r.failed;
        if (r.first_error.empty()) {
          r.first_error = e.error;
          r.first_unreadable = e.unreadable_file;
        }
        if (csv) {
          io::append_error_csv(r.text, e);
        } else {
          io::append_error_json(r.text, b.docs[doc_of[i]], e);
        }
      }
    }
  };

  // A lone invalid scenario keeps the single-scenario contract (exit 2, a
  // message, no output): hold the first record back until a second appears.
  std::size_t records = 0, failed = 0;
  bool header_written = false;
  std::optional<Result> held;
  // --header-units: the header names the first summary's unit system; a later one in the other
  // system is counted (its row is in its own units, as its units column says).
  std::optional<io::UnitSystem> header_system;
  std::size_t other_units = 0;
  auto header = [&]() {
    return io::summary_csv_header(o.header_units ? header_system.value_or(io::UnitSystem::si)
                                                 : std::optional<io::UnitSystem>());
  };
  Progress progress(0);
  auto emit = [&](const Result& r) {
    if (csv && !header_written) {
      out.write(header());
      header_written = true;
    }
    out.write(r.text);
  };
  auto consume = [&](Result& r) {
    records += r.records;
    failed += r.failed;
    for (io::UnitSystem u : r.units) {
      if (!header_system) header_system = u;
      other_units += u != *header_system;
    }
    progress.tick(r.records);
    if (records == 1 && r.failed == 1 && !r.from_array) {
      held = std::move(r);
      r = Result{};
      return;
    }
    if (held) {
      emit(*held);
      held.reset();
    }
    emit(r);
  };
  // Chunks of two batches (a batch already groups the documents that are
  // there): more than one, so that one scenario (`traj summary one.json`)
  // starts no thread.
  ordered_parallel<Batch, Result>(resolve_jobs(o.jobs), produce, work, consume, 2);
  progress.finish();
  if (held) throw io::InputError(held->first_error, held->first_unreadable);
  if (csv && !header_written) out.write(header());
  out.commit();
  if (o.header_units && other_units > 0) {
    std::fprintf(stderr, "traj: warning: --header-units: %zu summaries are not in the header's %s units (see their "
                 "units column)\n", other_units, std::string(io::to_string(*header_system)).c_str());
    return kSomeFailed;
  }
  return warnings.exit_code(failed);
}
}  // namespace

Action setup_summary(Command& app) {
  auto* sub = app.add_subcommand("summary", "Write one summary per scenario (JSON Lines, or CSV rows)");
  auto opt = std::make_shared<SummaryOptions>();
  opt->input.add_options(*sub);
  sub->add_option("--format", opt->format, "json (JSON Lines) or csv")->check(one_of({"json", "csv"}));
  add_header_units_option(*sub, opt->header_units);
  add_output_option(*sub, opt->output, "Write the summaries");
  add_jobs_option(*sub, opt->jobs);
  add_precision_option(*sub);
  add_pretty_option(*sub, &opt->format);
  return [sub, opt]() { return sub->parsed() ? run(*opt) : -1; };
}

}  // namespace traj::cli
