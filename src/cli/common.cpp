#include "common.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <unistd.h>

#include "signals.hpp"
#include "traj/io/error.hpp"

namespace traj::cli {

void ScenarioInput::add_options(CLI::App& app) {
  app.add_option("scenarios", files, "Scenario files (JSON object or array); '-' reads stdin");
  app.add_option("--set", sets, "Override a scenario value: key.path=value (repeatable)")->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one value per --set, so in "--set k=v -" the "-" stays positional
  // The names map to the enum; nothing else is accepted (CheckedTransformer would also take "0", "1", "2").
  static const std::pair<const char*, SolverChoice> kNames[] = {
      {"auto", SolverChoice::automatic}, {"analytic", SolverChoice::analytic}, {"numeric", SolverChoice::numeric}};
  CLI::Validator names(
      [](std::string& text) -> std::string {
        for (const auto& [name, value] : kNames) {
          if (text == name) {
            text = std::to_string(static_cast<int>(value));
            return {};
          }
        }
        return text + " not in {auto,analytic,numeric}";
      },
      "{auto,analytic,numeric}");
  app.add_option("--solver", solver, "auto (closed form when it applies), analytic or numeric")->transform(names);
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
      throw io::InputError(fmt::format("{}: --solver analytic: the closed form does not apply (drag or spin is on)", s.source));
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

namespace {
// Writes all of `data` to an open stream; false (errno set) on a short write or a failed flush.
bool write_all(std::FILE* f, const std::string& data) {
  return std::fwrite(data.data(), 1, data.size(), f) == data.size() && std::fflush(f) == 0;
}
}  // namespace

void write_output(const std::string& path, const std::string& data) {
  if (path.empty() || path == "-") {
    // Line-aligned chunks; Ctrl-C takes effect between them, so a reader sees whole lines.
    constexpr std::size_t kChunk = 1 << 16;
    const DeferSignals defer;
    for (std::size_t pos = 0; pos < data.size();) {
      std::size_t end = data.find('\n', std::min(data.size(), pos + kChunk) - 1);
      end = end == std::string::npos ? data.size() : end + 1;
      if (std::fwrite(data.data() + pos, 1, end - pos, stdout) != end - pos || std::fflush(stdout) != 0) {
        throw io::IoError(fmt::format("stdout: write error: {}", std::strerror(errno)));
      }
      pos = end;
      defer.check();
    }
    return;
  }
  // A device, FIFO or socket (/dev/stdout, /dev/full, a named pipe) is written in place: a
  // temporary beside it and a rename would replace the device node with a regular file.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st) &&
      !std::filesystem::is_directory(st)) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw io::IoError(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
    const bool ok = write_all(f, data);
    const int err = errno;
    if (std::fclose(f) != 0 || !ok) {
      throw io::IoError(fmt::format("{}: write error: {}", path, std::strerror(ok ? errno : err)));
    }
    return;
  }
  const std::string tmp = fmt::format("{}.tmp{}", path, ::getpid());
  const TempFileGuard guard(tmp);  // a signal from here on removes the temporary
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw io::IoError(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  const bool ok = write_all(f, data);
  const int err = errno;
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    throw io::IoError(fmt::format("{}: write error: {}", path, std::strerror(ok ? errno : err)));
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw io::IoError(fmt::format("{}: cannot write: {}", path, ec.message()));
  }
}

}  // namespace traj::cli
