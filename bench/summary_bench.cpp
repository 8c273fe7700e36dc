// The stages of `traj summary` on one JSON Lines line, the spin-golf scenario
// of bench/run_all.sh: parse (JSON to a validated Scenario), solve (the
// integration alone), write (the summary record), and all three in a row, as
// the batch loop does them. The difference between BM_SummaryLine and
// BM_SummarySolve is the per-scenario overhead of a batch.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "traj/io/batch.hpp"
#include "traj/io/writers.hpp"
#include "traj/solve.hpp"

namespace {

const char* const kGolfLine =
    R"({"name":"spin_golf","body":{"mass":0.0459,"diameter":0.0427},"drag":{"cd":0.25},)"
    R"("launch":{"speed":70,"angle":12},"spin":{"rate":300,"model":"nathan"},"wind":[0,0,3]})";

traj::io::Document golf_document() { return traj::io::Document{std::string(kGolfLine), std::string("-"), {}, 0, 1}; }

traj::io::Scenario golf_scenario() {
  std::vector<traj::io::BatchEntry> entries;
  traj::io::parse_document_entries(golf_document(), {}, entries);
  return *entries.front().scenario;
}

void BM_SummaryParse(benchmark::State& state) {
  const traj::io::Document d = golf_document();
  std::vector<traj::io::BatchEntry> entries;
  for (auto _ : state) {
    entries.clear();
    traj::io::parse_document_entries(d, {}, entries);
    benchmark::DoNotOptimize(entries.front().scenario->problem);
  }
}
BENCHMARK(BM_SummaryParse);

void BM_SummarySolve(benchmark::State& state) {
  const traj::io::Scenario s = golf_scenario();
  const traj::SolveOptions o;  // the solver is the problem's (solver.numeric)
  for (auto _ : state) {
    const traj::Summary sum = traj::solve(s.problem, o, nullptr);
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_SummarySolve);

void BM_SummaryWrite(benchmark::State& state) {
  const traj::io::Scenario s = golf_scenario();
  const traj::Summary sum = traj::solve(s.problem, traj::SolveOptions{}, nullptr);
  std::string out;
  for (auto _ : state) {
    out.clear();
    traj::io::append_summary_json(out, s, sum);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["bytes"] = benchmark::Counter(static_cast<double>(out.size()));
}
BENCHMARK(BM_SummaryWrite);

void BM_SummaryLine(benchmark::State& state) {
  const traj::io::Document d = golf_document();
  std::vector<traj::io::BatchEntry> entries;
  std::string out;
  for (auto _ : state) {
    entries.clear();
    out.clear();
    traj::io::parse_document_entries(d, {}, entries);
    const traj::io::Scenario& s = *entries.front().scenario;
    const traj::Summary sum = traj::solve(s.problem, traj::SolveOptions{}, nullptr);
    traj::io::append_summary_json(out, s, sum);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_SummaryLine);

}  // namespace
