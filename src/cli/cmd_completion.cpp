// traj completion bash|zsh (hidden): the shell completion script, generated
// from the subcommands' CLI11 definitions (their options, and the words of
// their one_of validators) and the table of scenario keys
// (traj/io/scenario_keys.hpp: the paths --set and --vary take, and the words
// a key takes after "--set KEY="), so the script cannot drift from either.
// CMake writes both scripts at build time (build/completions/).
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "usage.hpp"
#include "traj/io/scenario_keys.hpp"

namespace traj::cli {

namespace {

// What an option's value completes to.
enum class ValueKind { none, words, file, set_keys, vary_keys, subcommand };

struct OptionInfo {
  std::vector<std::string> names;  // "-o", "--output"
  std::string description;         // the first clause of the help text
  std::string type;                // "FILE", "KEY=VALUE"
  bool takes_value = false;
  bool repeatable = false;
  ValueKind kind = ValueKind::none;
  std::vector<std::string> words;
};

struct CommandInfo {
  std::string name;
  std::string description;
  std::vector<OptionInfo> options;
  bool positional = false;  // takes positional arguments
  ValueKind positional_kind = ValueKind::none;
  std::string positional_type;
};

// The words of a one_of validator: "TEXT:{csv,json}" gives csv, json.
std::vector<std::string> validator_words(const std::string& type) {
  std::vector<std::string> out;
  const std::size_t open = type.find(":{");
  if (open == std::string::npos) return out;
  const std::size_t close = type.find('}', open);
  std::string list = type.substr(open + 2, close - open - 2);
  for (std::size_t start = 0; start <= list.size();) {
    std::size_t comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    if (comma > start) out.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

std::string first_clause(std::string text) {
  for (const char* stop : {"; ", ". "}) {
    const std::size_t at = text.find(stop);
    if (at != std::string::npos) text.resize(at);
  }
  if (text.size() > 72) text = text.substr(0, 69) + "...";
  return text;
}

ValueKind kind_of(const std::string& type, const std::vector<std::string>& words) {
  if (!words.empty()) return ValueKind::words;
  if (type == "KEY=VALUE") return ValueKind::set_keys;
  if (type.starts_with("KEY=")) return ValueKind::vary_keys;
  if (type == "SUBCOMMAND") return ValueKind::subcommand;
  if (type.find("FILE") != std::string::npos) return ValueKind::file;
  return ValueKind::none;
}

std::vector<CommandInfo> commands_of(const Command& app) {
  std::vector<CommandInfo> out;
  for (const Command* sub : app.subcommands()) {
    if (sub->group_name().empty()) continue;  // hidden
    CommandInfo c;
    c.name = sub->name();
    c.description = first_clause(sub->description());
    for (const OptionSpec& o : sub->options()) {
      if (o.group.empty()) continue;  // hidden
      const std::string& full = o.type_name;
      const std::string type = full.substr(0, full.find(':'));
      const std::vector<std::string> words = validator_words(full);
      if (o.positional) {
        c.positional = true;
        c.positional_type = type;
        c.positional_kind = kind_of(type, words) == ValueKind::subcommand ? ValueKind::subcommand : ValueKind::file;
        continue;
      }
      OptionInfo i;
      for (const std::string& s : o.short_names) i.names.push_back("-" + s);
      for (const std::string& l : o.long_names) i.names.push_back("--" + l);
      i.description = first_clause(o.description);
      i.type = type;
      i.takes_value = o.expected_max > 0;
      i.repeatable = o.expected_max > 1;
      i.kind = i.takes_value ? kind_of(type, words) : ValueKind::none;
      i.words = words;
      c.options.push_back(std::move(i));
    }
    out.push_back(std::move(c));
  }
  return out;
}

// The scenario keys: every leaf path for --set, the quantities for --vary.
struct Keys {
  std::vector<std::string> all, quantities;
  std::vector<std::pair<std::string, std::vector<std::string>>> values;  // path, the words --set KEY= takes
};

Keys scenario_keys() {
  Keys k;
  for (const std::string& p : io::scenario_key_paths()) {
    const io::ScenarioKey* key = io::find_scenario_key(p);
    if (!key) continue;
    k.all.push_back(p);
    if (key->kind == io::KeyKind::quantity || key->kind == io::KeyKind::quantity_or_word) k.quantities.push_back(p);
    std::vector<std::string> words(key->words.begin(), key->words.end());
    if (key->kind == io::KeyKind::boolean) words = {"true", "false"};
    if (!words.empty()) k.values.emplace_back(p, std::move(words));
  }
  return k;
}

std::string join(const std::vector<std::string>& v, std::string_view sep = " ") {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : std::string(sep)) + s;
  return out;
}

// "recovery.0.deploy" as a shell pattern for any index: "recovery.[0-9]*.deploy" (bash), "recovery.<->.deploy" (zsh).
std::string any_index(const std::string& path, std::string_view index) {
  std::string out;
  std::size_t start = 0;
  for (std::size_t at; (at = path.find(".0.", start)) != std::string::npos; start = at + 2) {
    out += path.substr(start, at - start) + "." + std::string(index);
  }
  return out + path.substr(start);
}

std::string bash_script(const std::vector<CommandInfo>& commands, const Keys& keys) {
  std::vector<std::string> names;
  for (const CommandInfo& c : commands) names.push_back(c.name);
  std::string s;
  s += "# bash completion for traj. Generated by `traj completion bash` from traj's own option and\n"
       "# scenario-key definitions; do not edit. Install as\n"
       "# /usr/share/bash-completion/completions/traj, or source it from ~/.bashrc.\n\n";
  s += fmt::format("_traj_set_keys='{}'\n", join(keys.all));
  s += fmt::format("_traj_vary_keys='{}'\n\n", join(keys.quantities));
  s += "# The words KEY takes after --set KEY=.\n_traj_key_values() {\n  case $1 in\n";
  for (const auto& [path, words] : keys.values) s += fmt::format("    {}) echo '{}' ;;\n", any_index(path, "[0-9]*"), join(words));
  s += "  esac\n}\n\n";
  s += "# What option $2 of subcommand $1 takes: words, or @file, @set, @vary, @subcommand, @value; nothing: a flag.\n"
       "_traj_option() {\n  case $1:$2 in\n";
  for (const CommandInfo& c : commands) {
    for (const OptionInfo& o : c.options) {
      if (!o.takes_value) continue;
      std::vector<std::string> pats;
      for (const std::string& n : o.names) pats.push_back(c.name + ":" + n);
      std::string what;
      switch (o.kind) {
        case ValueKind::words: what = join(o.words); break;
        case ValueKind::file: what = "@file"; break;
        case ValueKind::set_keys: what = "@set"; break;
        case ValueKind::vary_keys: what = "@vary"; break;
        case ValueKind::subcommand: what = "@subcommand"; break;
        case ValueKind::none: what = "@value"; break;
      }
      s += fmt::format("    {}) echo '{}' ;;\n", join(pats, "|"), what);
    }
  }
  s += "  esac\n}\n\n";
  s += "# The options of subcommand $1.\n_traj_options() {\n  case $1 in\n";
  for (const CommandInfo& c : commands) {
    std::vector<std::string> opts;
    for (const OptionInfo& o : c.options) opts.insert(opts.end(), o.names.begin(), o.names.end());
    s += fmt::format("    {}) echo '{}' ;;\n", c.name, join(opts));
  }
  s += "  esac\n}\n\n";
  s += fmt::format("_traj_subcommands='{}'\n\n", join(names));
  s += R"sh(# Candidates for the word $3 as the value of option $2 of subcommand $1.
_traj_values() {
  local what
  what=$(_traj_option "$1" "$2")
  case $what in
    @file) compgen -f -- "$3" ;;
    @subcommand) compgen -W "$_traj_subcommands" -- "$3" ;;
    @set)
      if [[ $3 == *=* ]]; then
        local key=${3%%=*} w all=
        for w in $(_traj_key_values "$key"); do all+=" $key=$w"; done
        compgen -W "$all" -- "$3"
      else
        compgen -W "$_traj_set_keys" -S = -- "$3"
      fi ;;
    @vary) [[ $3 == *=* ]] || compgen -W "$_traj_vary_keys" -S = -- "$3" ;;
    @value) ;;
    *) compgen -W "$what" -- "$3" ;;
  esac
}

_traj() {
  COMPREPLY=()
  # The words as typed: bash splits at = and : (COMP_WORDBREAKS), "--set spin.model=" is one word here.
  local -a words=()
  local i w
  for ((i = 0; i <= COMP_CWORD; i++)); do
    w=${COMP_WORDS[i]}
    if ((i > 1 && ${#words[@]} > 1)) && [[ $w == [=:]* || ${words[-1]} == *[=:] ]]; then
      words[-1]+=$w
    else
      words+=("$w")
    fi
  done
  local n=${#words[@]} cur=${words[-1]} prev=
  ((n > 1)) && prev=${words[n - 2]}
  local sub=${words[1]} what cands
  if ((n == 2)); then
    cands=$(compgen -W "$_traj_subcommands --help --version" -- "$cur")
  elif [[ $cur == --*=* ]]; then
    local opt=${cur%%=*}
    what=$(_traj_option "$sub" "$opt")
    [[ -n $what ]] && cands=$(_traj_values "$sub" "$opt" "${cur#*=}" | sed "s|^|$opt=|")
  elif [[ $prev == -* ]] && what=$(_traj_option "$sub" "$prev") && [[ -n $what ]]; then
    cands=$(_traj_values "$sub" "$prev" "$cur")
  elif [[ $cur == -* ]]; then
    cands=$(compgen -W "$(_traj_options "$sub")" -- "$cur")
  elif [[ $sub == help && $n == 3 ]]; then
    cands=$(compgen -W "$_traj_subcommands" -- "$cur")
  else
    return 0  # a scenario file: the shell's file names (complete -o default)
  fi
  mapfile -t COMPREPLY <<<"$cands"
  [[ -z ${COMPREPLY[0]} ]] && COMPREPLY=()
  # Keys end with "=": no space after them, the value follows.
  [[ ${COMPREPLY[*]} == *= ]] && compopt -o nospace 2>/dev/null
  # Bash replaces only the text after the last = or : of the word.
  local strip=${cur%"${cur##*[=:]}"}
  [[ -n $strip ]] && COMPREPLY=("${COMPREPLY[@]#"$strip"}")
  return 0
}
complete -o default -F _traj traj
)sh";
  return s;
}

// zsh _arguments: escapes for the text between [ and ], inside single quotes.
std::string zsh_text(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\'') out += "'\\''";
    else if (c == '[' || c == ']' || c == ':' || c == '\\') out += std::string("\\") + c;
    else out += c;
  }
  return out;
}

std::string zsh_script(const std::vector<CommandInfo>& commands, const Keys& keys) {
  std::string s;
  s += "#compdef traj\n"
       "# zsh completion for traj. Generated by `traj completion zsh` from traj's own option and\n"
       "# scenario-key definitions; do not edit. Install as _traj in a directory of $fpath\n"
       "# (/usr/share/zsh/vendor-completions).\n\n";
  s += fmt::format("_traj_set_keys=({})\n", join(keys.all));
  s += fmt::format("_traj_vary_keys=({})\n\n", join(keys.quantities));
  s += "# --set KEY=VALUE: the keys, then the words KEY takes.\n_traj_set() {\n  if compset -P '*='; then\n"
       "    case ${IPREFIX%=} in\n";
  for (const auto& [path, words] : keys.values) s += fmt::format("      ({}) compadd -- {} ;;\n", any_index(path, "<->"), join(words));
  s += "    esac\n  else\n    compadd -S '=' -q -a _traj_set_keys\n  fi\n}\n\n";
  s += "_traj_vary() {\n  compset -P '*=' && return\n  compadd -S '=' -q -a _traj_vary_keys\n}\n\n";
  std::vector<std::string> subs;
  for (const CommandInfo& c : commands) subs.push_back(fmt::format("'{}:{}'", c.name, zsh_text(c.description)));
  std::vector<std::string> names;
  for (const CommandInfo& c : commands) names.push_back(c.name);
  s += "_traj() {\n  local -a subcommands\n";
  s += fmt::format("  subcommands=(\n    {}\n  )\n", join(subs, "\n    "));
  s += "  if (( CURRENT == 2 )); then\n    _describe -t commands 'traj subcommand' subcommands\n    return\n  fi\n";
  s += "  local sub=${words[2]}\n  shift words\n  (( CURRENT-- ))\n  case $sub in\n";
  for (const CommandInfo& c : commands) {
    s += fmt::format("    ({})\n      _arguments -S \\\n", c.name);
    for (const OptionInfo& o : c.options) {
      const std::string group = o.names.size() > 1 && !o.repeatable ? fmt::format("({})", join(o.names)) : "";
      std::string value;
      if (o.takes_value) {
        std::string action;
        switch (o.kind) {
          case ValueKind::words: action = fmt::format("({})", join(o.words)); break;
          case ValueKind::file: action = "_files"; break;
          case ValueKind::set_keys: action = "_traj_set"; break;
          case ValueKind::vary_keys: action = "_traj_vary"; break;
          case ValueKind::subcommand: action = fmt::format("({})", join(names)); break;
          case ValueKind::none: action = " "; break;
        }
        value = fmt::format(":{}:{}", zsh_text(o.type.empty() ? "VALUE" : o.type), action);
      }
      for (const std::string& n : o.names) {
        s += fmt::format("        '{}{}{}[{}]{}' \\\n", group, o.repeatable ? "*" : "", n, zsh_text(o.description),
                         value);
      }
    }
    if (c.positional) {
      if (c.positional_kind == ValueKind::subcommand) {
        s += fmt::format("        '1:{}:({})' \\\n", zsh_text(c.positional_type), join(names));
      } else {
        s += "        '*:scenario file:_files' \\\n";
      }
    }
    s += "        ;;\n";
  }
  s += "  esac\n}\n\n_traj \"$@\"\n";
  return s;
}

}  // namespace

Action setup_completion(Command& app) {
  auto* sub = app.add_subcommand("completion", "Print the shell completion script: traj completion bash|zsh");
  sub->group("");  // hidden: the scripts are installed (share/bash-completion, share/zsh)
  auto shell = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  sub->add_option("shell", *shell, "bash or zsh")->type_name("SHELL")->required()->check(one_of({"bash", "zsh"}));
  add_output_option(*sub, *output, "Write the script");
  return [&app, sub, shell, output]() {
    if (!sub->parsed()) return -1;
    const std::vector<CommandInfo> commands = commands_of(app);
    const Keys keys = scenario_keys();
    write_output(*output, *shell == "bash" ? bash_script(commands, keys) : zsh_script(commands, keys));
    return static_cast<int>(kOk);
  };
}

}  // namespace traj::cli
