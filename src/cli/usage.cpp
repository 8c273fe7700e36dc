#include "usage.hpp"

#include <algorithm>
#include <charconv>
#include <memory>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "common.hpp"
#include "output.hpp"
#include "traj/io/error.hpp"
#include "traj/io/writers.hpp"

namespace traj::cli {

namespace {

std::string did_you_mean(const std::string& hint) {
  return hint.empty() ? std::string() : fmt::format("; did you mean \"{}\"?", hint);
}

std::string suggest(std::string_view word, const std::vector<std::string>& names) {
  const std::vector<std::string_view> views(names.begin(), names.end());
  return io::closest(word, views);
}

std::string join(const std::vector<std::string>& names, std::string_view sep) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += sep;
    out += n;
  }
  return out;
}

}  // namespace

Action setup_help(Command& app) {
  auto* sub = app.add_subcommand("help", "Print the help of traj, or of SUBCOMMAND (its options): traj help run");
  auto topic = std::make_shared<std::string>();
  sub->add_option("subcommand", *topic, "The subcommand whose options to list")->type_name("SUBCOMMAND");
  return [&app, sub, topic]() {
    if (!sub->parsed()) return -1;
    return print_help(app, *topic);
  };
}

Check one_of(std::vector<std::string> names) {
  const std::string desc = fmt::format("{{{}}}", join(names, ","));
  return Check{
      [names](std::string& text) -> std::string {
        if (std::find(names.begin(), names.end(), text) != names.end()) return {};
        return fmt::format("must be one of {}, got \"{}\"{}", join(names, ", "), io::clip(text),
                           did_you_mean(suggest(text, names)));
      },
      desc};
}

Check column_list() {
  return Check{[](std::string& text) -> std::string {
                 if (text.empty()) return "give at least one column (leave the option out for every column), got \"\"";
                 return {};
               },
               ""};
}

Check whole_number(std::uint64_t min, std::uint64_t max) {
  return Check{
      [min, max](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || ec != std::errc() || ptr != end || v < min || v > max) {
          if (max == UINT64_MAX) {
            return fmt::format("must be a whole number >= {} (below 2^64), got \"{}\"", min, io::clip(text));
          }
          return fmt::format("must be a whole number from {} to {}, got \"{}\"", min, max, io::clip(text));
        }
        return {};
      },
      ""};
}

Check positive_si_quantity(const std::string& name, io::Dim d) {
  return Check{
      [name, d](std::string& text) -> std::string {
        double si = 0.0;
        try {
          si = io::parse_quantity(text, d, io::UnitSystem::si, name);
        } catch (const io::InputError& e) {
          std::string_view m = e.what();  // "NAME: why": CLI11 puts the name in front again
          if (m.starts_with(name + ": ")) m.remove_prefix(name.size() + 2);
          return std::string(m);
        }
        if (!(si > 0.0)) {
          return fmt::format("must be > 0 {}, got {}", io::unit_symbol(d, io::UnitSystem::si), io::clip(text));
        }
        text = fmt::format("{}", si);  // the option reads the SI number, exactly
        return {};
      },
      ""};
}

void add_jobs_option(Command& app, unsigned& jobs) {
  app.add_option("-j,--jobs", jobs, "Worker threads, 1-1024 (default, or 0: all cores)")->check(whole_number(0, 1024));
}

void add_precision_option(Command& app) {
  app.add_option_function(
         "--precision", [](const int& digits) { io::set_significant_digits(digits); },
         "Significant digits of the numbers printed, 1-17 (default: the shortest form that reads back exactly)")
      ->type_name("N")
      ->check(whole_number(1, 17));
}

void add_header_units_option(Command& app, bool& flag) {
  app.add_flag("--header-units", flag,
               "CSV header names with their units, as the output unit system says: x[m], speed[ft/s], t[s] "
               "(dimensionless: no brackets)");
}

std::optional<io::UnitSystem> header_units(bool flag, const std::string& format,
                                           const std::vector<io::UnitSystem>& units) {
  if (!flag) return std::nullopt;
  if (format != "csv") throw io::InputError(fmt::format("--header-units: only with --format csv, not {}", format));
  for (io::UnitSystem u : units) {
    if (u != units.front()) {
      throw io::InputError("--header-units: the scenarios mix SI and English units (one header names one unit system)");
    }
  }
  return units.empty() ? io::UnitSystem::si : units.front();
}

void add_pretty_option(Command& app, const std::string* format) {
  app.add_flag_function(
      "--pretty",
      [format](std::int64_t) {
        if (format && *format != "json") {
          throw io::InputError(fmt::format("--pretty: only with --format json, not {}", *format));
        }
        io::set_pretty_json(true);
      },
      "JSON output indented, one key a line (a batch is then no longer JSON Lines)");
}

}  // namespace traj::cli
