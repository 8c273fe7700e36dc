#include "usage.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <string_view>

#include <fmt/format.h>

#include "common.hpp"
#include "output.hpp"
#include "traj/io/error.hpp"
#include "traj/io/writers.hpp"

namespace traj::cli {

namespace {

// "traj" or "traj run": how an error line starts.
std::string prefix(const CLI::App* sub) { return sub ? "traj " + sub->get_name() : "traj"; }

std::string did_you_mean(const std::string& hint) {
  return hint.empty() ? std::string() : fmt::format("; did you mean \"{}\"?", hint);
}

std::string suggest(std::string_view word, const std::vector<std::string>& names) {
  const std::vector<std::string_view> views(names.begin(), names.end());
  return io::closest(word, views);
}

// Those the help lists: not the hidden ones (`completion`, `manpage`: no group).
std::vector<const CLI::App*> all_subcommands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App* s) { return !s->get_group().empty(); });
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* s : all_subcommands(app)) names.push_back(s->get_name());
  return names;
}

const CLI::App* find_subcommand(const CLI::App& app, std::string_view name) {
  for (const CLI::App* s : all_subcommands(app))
    if (s->get_name() == name) return s;
  return nullptr;
}

// The subcommand the command line selected, if it got that far.
const CLI::App* selected(const CLI::App& app) {
  const std::vector<CLI::App*> subs = app.get_subcommands();
  return subs.empty() ? nullptr : subs.front();
}

std::string subcommand_list(const CLI::App& app) {
  std::string list;
  for (const std::string& n : subcommand_names(app)) list += (list.empty() ? "" : ", ") + n;
  return list;
}

// `traj summry`, `traj help nosuch`: the closest name, or the list when none is close.
std::string unknown_subcommand(const CLI::App& app, std::string_view who, const std::string& name) {
  const std::string hint = suggest(name, subcommand_names(app));
  if (!hint.empty()) return fmt::format("{}: unknown subcommand \"{}\"{}", who, io::clip(name), did_you_mean(hint));
  return fmt::format("{}: unknown subcommand \"{}\" (subcommands: {})", who, io::clip(name), subcommand_list(app));
}

// `traj summry`, `traj run --formt`, `traj terminal extra`.
std::string unknown_message(const CLI::App& app, const CLI::App* sub, const std::string& token) {
  const CLI::App& where = sub ? *sub : app;
  if (token.size() > 1 && token[0] == '-') {
    const std::string name = token.substr(0, token.find('='));
    const std::size_t start = name.find_first_not_of('-');
    std::string hint;
    if (start != std::string::npos && name.size() - start >= 3) {  // one or two letters: nothing is "close"
      std::vector<std::string> longs;
      for (const CLI::Option* o : where.get_options())
        for (const std::string& l : o->get_lnames()) longs.push_back(l);
      hint = suggest(std::string_view(name).substr(start), longs);
      if (!hint.empty()) hint = "--" + hint;
    }
    return fmt::format("{}: unknown option \"{}\"{}", prefix(sub), io::clip(name), did_you_mean(hint));
  }
  if (!sub) return unknown_subcommand(app, "traj", token);
  return fmt::format("{}: unexpected argument \"{}\"", prefix(sub), io::clip(token));
}

bool looks_like_option(const std::string& t) {
  return t.size() > 1 && t[0] == '-' && !std::isdigit(static_cast<unsigned char>(t[1])) && t[1] != '.';
}

// The option given last on the line without its value ("--interval" at the end).
const CLI::Option* option_missing_value(const CLI::App& where, const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& t = args[i];
    if (t == "--") break;
    if (!looks_like_option(t) || t.find('=') != std::string::npos) continue;
    const CLI::Option* o = where.get_option_no_throw(t);
    if (!o || o->get_expected_max() == 0) continue;  // not this subcommand's, or a flag
    if (i + 1 == args.size() || looks_like_option(args[i + 1])) return o;
  }
  return nullptr;
}

// A flag given a value it cannot take ("--max-range=maybe").
const CLI::Option* flag_with_value(const CLI::App& where, const std::vector<std::string>& args, std::string& value) {
  for (const std::string& t : args) {
    if (t == "--") break;
    const std::size_t eq = t.find('=');
    if (!looks_like_option(t) || eq == std::string::npos) continue;
    const CLI::Option* o = where.get_option_no_throw(t.substr(0, eq));
    if (o && o->get_expected_max() == 0) {
      value = t.substr(eq + 1);
      return o;
    }
  }
  return nullptr;
}

// The one line for a CLI11 error.
std::string usage_message(const CLI::App& app, const CLI::ParseError& e, const std::vector<std::string>& args) {
  const CLI::App* sub = selected(app);
  // What CLI11 could not place comes first: it is what the user mistyped.
  for (const CLI::App* a : {&app, sub}) {
    if (!a) continue;
    const std::vector<std::string> extra = a->remaining(false);
    if (!extra.empty()) return unknown_message(app, a == &app ? nullptr : sub, extra.front());
  }
  const CLI::App& where = sub ? *sub : app;
  const std::string what = io::one_line(e.what());
  if (dynamic_cast<const CLI::RequiredError*>(&e)) {
    if (!sub) {
      return fmt::format("traj: give a subcommand: {} (traj help SUBCOMMAND lists its options)", subcommand_list(app));
    }
    for (const CLI::Option* o : where.get_options()) {
      if (o->get_required() && o->count() == 0) {
        return fmt::format("{}: {} is required ({})", prefix(sub), o->get_name(), o->get_type_name());
      }
    }
  } else if (dynamic_cast<const CLI::ExcludesError*>(&e)) {
    for (const CLI::Option* o : where.get_options()) {
      if (o->count() == 0) continue;
      for (const CLI::Option* x : o->get_excludes()) {
        if (x->count() > 0) {
          return fmt::format("{}: {} and {}: give one, not both", prefix(sub), o->get_name(), x->get_name());
        }
      }
    }
  } else if (dynamic_cast<const CLI::RequiresError*>(&e)) {
    for (const CLI::Option* o : where.get_options()) {
      if (o->count() == 0) continue;
      for (const CLI::Option* x : o->get_needs()) {
        if (x->count() == 0) return fmt::format("{}: {} needs {}", prefix(sub), o->get_name(), x->get_name());
      }
    }
  } else if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    if (const CLI::Option* o = option_missing_value(where, args)) {
      return fmt::format("{}: {}: missing value ({})", prefix(sub), o->get_name(), o->get_type_name());
    }
  } else if (dynamic_cast<const CLI::ConversionError*>(&e)) {
    std::string value;
    if (const CLI::Option* o = flag_with_value(where, args, value)) {
      return fmt::format("{}: {}: a flag takes no value, got \"{}\"", prefix(sub), o->get_name(), io::clip(value));
    }
  }
  // ValidationError: "--name: " and our validator's message; anything else as CLI11 says it.
  return fmt::format("{}: {}", prefix(sub), what);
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

std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv) {
  const std::vector<std::string> args(argv + std::min(argc, 1), argv + argc);
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::CallForHelp&) {
    write_output("", app.help());  // the selected subcommand's help, when there is one
  } catch (const CLI::CallForAllHelp&) {
    write_output("", app.help("", CLI::AppFormatMode::All));
  } catch (const CLI::CallForVersion& e) {
    write_output("", std::string(e.what()) + "\n");
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s\n", io::one_line(usage_message(app, e, args)).c_str());
    return kInvalidInput;
  }
  return kOk;
}

Action setup_help(CLI::App& app) {
  auto* sub = app.add_subcommand("help", "Print the help of traj, or of SUBCOMMAND (its options): traj help run");
  auto topic = std::make_shared<std::string>();
  sub->add_option("subcommand", *topic, "The subcommand whose options to list")->type_name("SUBCOMMAND");
  return [&app, sub, topic]() {
    if (!sub->parsed()) return -1;
    if (topic->empty()) {
      write_output("", app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal));
      return static_cast<int>(kOk);
    }
    const CLI::App* target = find_subcommand(app, *topic);
    if (!target) {
      std::fprintf(stderr, "%s\n", io::one_line(unknown_subcommand(app, "traj help", *topic)).c_str());
      return static_cast<int>(kInvalidInput);
    }
    write_output("", target->get_formatter()->make_help(target, app.get_name() + " " + target->get_name(),
                                                        CLI::AppFormatMode::Normal));
    return static_cast<int>(kOk);
  };
}

CLI::Validator one_of(std::vector<std::string> names) {
  const std::string desc = "{" + join(names, ",") + "}";
  return CLI::Validator(
      [names](std::string& text) -> std::string {
        if (std::find(names.begin(), names.end(), text) != names.end()) return {};
        return fmt::format("must be one of {}, got \"{}\"{}", join(names, ", "), io::clip(text),
                           did_you_mean(suggest(text, names)));
      },
      desc);
}

CLI::Validator whole_number(std::uint64_t min, std::uint64_t max) {
  return CLI::Validator(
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
      "");
}

CLI::Validator positive_si_quantity(const std::string& name, io::Dim d) {
  return CLI::Validator(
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
      "");
}

void add_jobs_option(CLI::App& app, unsigned& jobs) {
  app.add_option("-j,--jobs", jobs, "Worker threads, 1-1024 (default, or 0: all cores)")->check(whole_number(0, 1024));
}

void add_precision_option(CLI::App& app) {
  app.add_option_function<int>(
         "--precision", [](const int& digits) { io::set_significant_digits(digits); },
         "Significant digits of the numbers printed, 1-17 (default: the shortest form that reads back exactly)")
      ->type_name("N")
      ->check(whole_number(1, 17));
}

void add_header_units_option(CLI::App& app, bool& flag) {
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

void add_pretty_option(CLI::App& app) {
  app.add_flag_function(
      "--pretty", [](std::int64_t) { io::set_pretty_json(true); },
      "JSON output indented, one key a line (a batch is then no longer JSON Lines)");
}

}  // namespace traj::cli
