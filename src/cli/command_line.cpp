#include "command_line.hpp"

#include <cctype>
#include <cstdio>
#include <string_view>
#include <utility>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "common.hpp"
#include "output.hpp"
#include "traj/io/error.hpp"

namespace traj::cli {

namespace {

CLI::Validator validator(Check c) { return CLI::Validator(std::move(c.test), std::move(c.description)); }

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

}  // namespace

Option* Option::type_name(std::string name) {
  o_->type_name(std::move(name));
  return this;
}
Option* Option::check(Check c) {
  o_->check(validator(std::move(c)));
  return this;
}
Option* Option::transform(Check c) {
  o_->transform(validator(std::move(c)));
  return this;
}
Option* Option::required() {
  o_->required();
  return this;
}
Option* Option::allow_extra_args(bool allow) {
  o_->allow_extra_args(allow);
  return this;
}
Option* Option::excludes(Option* other) {
  o_->excludes(other->o_);
  return this;
}

Command::Command(std::string description, std::string name)
    : own_(std::make_unique<CLI::App>(std::move(description), std::move(name))), app_(own_.get()) {}

Command::Command(CLI::App* app) : app_(app) {}

Command::~Command() = default;

Command* Command::add_subcommand(std::string name, std::string description) {
  // Not make_unique: the constructor that wraps a CLI11 subcommand is private.
  subs_.push_back(std::unique_ptr<Command>(new Command(app_->add_subcommand(std::move(name), std::move(description)))));
  return subs_.back().get();
}

Command* Command::group(std::string name) {
  app_->group(std::move(name));
  return this;
}

Command* Command::require_subcommand(int n) {
  app_->require_subcommand(n);
  return this;
}

void Command::set_version_flag(std::string name, std::string version) {
  app_->set_version_flag(std::move(name), std::move(version));
}

Option* Command::wrap(CLI::Option* o) {
  options_.push_back(std::unique_ptr<Option>(new Option(o)));
  return options_.back().get();
}

Option* Command::add_option(std::string name, std::string& into, std::string help) {
  return wrap(app_->add_option(std::move(name), into, std::move(help)));
}
Option* Command::add_option(std::string name, std::vector<std::string>& into, std::string help) {
  return wrap(app_->add_option(std::move(name), into, std::move(help)));
}
Option* Command::add_option(std::string name, double& into, std::string help) {
  return wrap(app_->add_option(std::move(name), into, std::move(help)));
}
Option* Command::add_option(std::string name, int& into, std::string help) {
  return wrap(app_->add_option(std::move(name), into, std::move(help)));
}
Option* Command::add_option(std::string name, unsigned& into, std::string help) {
  return wrap(app_->add_option(std::move(name), into, std::move(help)));
}
Option* Command::add_option(std::string name, std::uint64_t& into, std::string help) {
  return wrap(app_->add_option(std::move(name), into, std::move(help)));
}
Option* Command::add_option(std::string name, SolverChoice& into, std::string help) {
  return wrap(app_->add_option(std::move(name), into, std::move(help)));
}
Option* Command::add_flag(std::string name, bool& into, std::string help) {
  return wrap(app_->add_flag(std::move(name), into, std::move(help)));
}

Option* Command::add_option_function(std::string name, std::function<void(const int&)> f, std::string help) {
  return wrap(app_->add_option_function<int>(std::move(name), std::move(f), std::move(help)));
}
Option* Command::add_flag_function(std::string name, std::function<void(std::int64_t)> f, std::string help) {
  return wrap(app_->add_flag_function(std::move(name), std::move(f), std::move(help)));
}

void Command::footer(std::string text) { app_->footer(std::move(text)); }
void Command::footer(std::function<std::string()> text) { app_->footer(std::move(text)); }

bool Command::parsed() const { return app_->parsed(); }

std::string Command::name() const { return app_->get_name(); }
std::string Command::description() const { return app_->get_description(); }
std::string Command::group_name() const { return app_->get_group(); }
std::string Command::version() const { return app_->version(); }

std::vector<OptionSpec> Command::options() const {
  std::vector<OptionSpec> out;
  for (const CLI::Option* o : app_->get_options()) {
    OptionSpec s;
    s.name = o->get_name();
    s.all_names = o->get_name(false, true);
    s.positional_name = o->get_name(true, false);
    s.short_names = o->get_snames();
    s.long_names = o->get_lnames();
    s.description = o->get_description();
    s.type_name = o->get_type_name();
    s.group = o->get_group();
    s.positional = o->get_positional();
    s.required = o->get_required();
    s.type_size = o->get_type_size();
    s.expected_max = o->get_expected_max();
    s.repeats = o->get_expected_max() >= CLI::detail::expected_max_vector_size;
    for (const CLI::Option* x : o->get_excludes()) s.excludes.push_back(x->get_name());
    for (const CLI::Option* x : o->get_needs()) s.needs.push_back(x->get_name());
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<const Command*> Command::subcommands() const {
  std::vector<const Command*> out;
  for (const auto& s : subs_) out.push_back(s.get());
  return out;
}

std::vector<Command*> Command::subcommands() {
  std::vector<Command*> out;
  for (const auto& s : subs_) out.push_back(s.get());
  return out;
}

std::optional<int> parse_command_line(Command& command, int argc, const char* const* argv) {
  CLI::App& app = *command.app_;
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


int print_help(const Command& command, const std::string& subcommand) {
  const CLI::App& app = *command.app_;
  if (subcommand.empty()) {
    write_output("", app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal));
    return static_cast<int>(kOk);
  }
  const CLI::App* target = find_subcommand(app, subcommand);
  if (!target) {
    std::fprintf(stderr, "%s\n", io::one_line(unknown_subcommand(app, "traj help", subcommand)).c_str());
    return static_cast<int>(kInvalidInput);
  }
  write_output("", target->get_formatter()->make_help(target, app.get_name() + " " + target->get_name(),
                                                      CLI::AppFormatMode::Normal));
  return static_cast<int>(kOk);
}

}  // namespace traj::cli
