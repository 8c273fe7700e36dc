#include "common.hpp"

#include <cstdio>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "traj/io/error.hpp"
#include "traj/io/limits.hpp"
#include "usage.hpp"

namespace traj::cli {

void ScenarioInput::add_options(CLI::App& app) {
  app.add_option("scenarios", files, "Scenario files (JSON object or array); '-' reads stdin");
  app.add_option("--set", sets, "Override a scenario value: key.path=value (repeatable)")->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one value per --set, so in "--set k=v -" the "-" stays positional
  // The names map to the enum; nothing else is accepted (CheckedTransformer would also take "0", "1", "2").
  static const std::pair<const char*, SolverChoice> kNames[] = {
      {"auto", SolverChoice::automatic}, {"analytic", SolverChoice::analytic}, {"numeric", SolverChoice::numeric}};
  const CLI::Validator names = one_of({"auto", "analytic", "numeric"});
  CLI::Validator to_enum(
      [names](std::string& text) -> std::string {
        if (std::string why = names(text); !why.empty()) return why;
        for (const auto& [name, value] : kNames) {
          if (text == name) text = std::to_string(static_cast<int>(value));
        }
        return {};
      },
      names.get_description());
  app.add_option("--solver", solver, "auto (closed form when it applies), analytic or numeric")->transform(to_enum);
}

std::vector<io::Scenario> ScenarioInput::load() const {
  std::vector<io::Override> overrides;
  for (const std::string& s : sets) overrides.push_back(io::parse_override(s));
  std::vector<io::Scenario> all;
  if (files.empty()) {
    if (overrides.empty()) throw io::InputError("no scenario: give a file, '-' for stdin, or --set key=value");
    all = io::parse_scenarios("{}", io::SourceInfo{"--set", ""}, overrides);
  }
  for (const std::string& f : files) {
    auto batch = io::load_scenarios(f, overrides);
    for (auto& s : batch) all.push_back(std::move(s));
  }
  for (const io::Scenario& s : all) {
    if (solver == SolverChoice::analytic && !closed_form_applies(s.problem)) {
      throw io::InputError(fmt::format("{}: --solver analytic: the closed form does not apply ({})", s.source,
                                       closed_form_blocker(s.problem)));
    }
  }
  return all;
}

SolveOptions ScenarioInput::options_for(const io::Scenario& s, double interval_override) const {
  SolveOptions o;
  o.interval = interval_override > 0.0 ? interval_override : (s.interval > 0.0 ? s.interval : io::default_interval(s));
  o.force_numeric = solver == SolverChoice::numeric || (solver == SolverChoice::automatic && s.force_numeric);
  return o;
}

Warnings::~Warnings() {
  if (settings_ > kShown) std::fprintf(stderr, "traj: warning: %zu more settings with no effect\n", settings_ - kShown);
  if (incomplete_ > kShown) std::fprintf(stderr, "traj: warning: %zu more incomplete runs\n", incomplete_ - kShown);
  if (unreached_ > kShown) {
    std::fprintf(stderr, "traj: warning: %zu more runs that never reach the target plane\n", unreached_ - kShown);
  }
}

void Warnings::line(std::size_t& count, const std::string& text) {
  const std::lock_guard<std::mutex> lock(m_);
  if (++count <= kShown) std::fprintf(stderr, "traj: warning: %s\n", io::one_line(text).c_str());
}

void Warnings::settings(const io::Scenario& s) {
  for (const std::string& w : s.warnings) line(settings_, fmt::format("{}: {}", s.source, w));
}

bool Warnings::result(const io::Scenario& s, const Summary& sum) {
  if (const std::optional<std::string> why = io::incomplete_reason(s, sum)) {
    line(incomplete_, fmt::format("{}: {}: incomplete ({}): {}", s.source, s.name, to_string(sum.status), *why));
    return true;
  }
  if (const std::optional<std::string> why = io::unreached_reason(s, sum)) {
    line(unreached_, fmt::format("{}: {}: {}", s.source, s.name, *why));
    return true;
  }
  return false;
}

std::size_t Warnings::incomplete() const {
  const std::lock_guard<std::mutex> lock(m_);
  return incomplete_;
}

int Warnings::exit_code(std::size_t failed) const {
  if (failed > 0) return kSomeFailed;
  const std::lock_guard<std::mutex> lock(m_);
  if (incomplete_ > 0) return kIncomplete;
  return unreached_ > 0 ? kNoSolution : kOk;
}

}  // namespace traj::cli
