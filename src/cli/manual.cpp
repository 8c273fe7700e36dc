#include "manual.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <system_error>
#include <vector>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "common.hpp"
#include "output.hpp"

// The installed examples directory, under the prefix and from the directory of the traj
// binary (CMake sets both from GNUInstallDirs).
#ifndef TRAJ_EXAMPLES_DOCDIR
#define TRAJ_EXAMPLES_DOCDIR "share/doc/traj/examples"
#endif
#ifndef TRAJ_EXAMPLES_FROM_BIN
#define TRAJ_EXAMPLES_FROM_BIN "../share/doc/traj/examples"
#endif

namespace traj::cli {

namespace {

// Two a subcommand, in the order of the help. Each runs in a fraction of a second and
// exits 0 (the examples test runs them all); a file it writes goes to the current directory.
constexpr Example kExamples[] = {
    {"run", "traj run scenarios/fig6-10_cannon.json",
     "The book's Figure 6-10 cannon, without drag and with two linear drags: CSV rows t,x,y,... with a "
     "scenario column."},
    {"run", "traj run scenarios/golf_slice.json --format json --interval 0.25 --columns t,x,y,z",
     "A sliced golf drive as JSON: its summary and a row every 0.25 s of only t, x, y and z."},
    {"summary", "traj summary scenarios/rifle_308_g1.json",
     "One JSON line: range, apex, time of flight, impact speed and angle of a .308 rifle bullet (G1 drag)."},
    {"summary", "traj summary scenarios/target_higher_si.json scenarios/target_lower_si.json --format csv",
     "Two scenarios, one CSV row each under one header."},
    {"terminal", "traj terminal --mass 80 --area 0.7 --cd 1",
     "Terminal velocity of an 80 kg skydiver: sqrt(2 m g / (Cd rho A))."},
    {"terminal", "traj terminal --units english --weight \"0.1 lb\" --diameter 1.68in --cd smooth_sphere",
     "A golf-ball-sized sphere in English units, with Cd from the Reynolds number."},
    {"plot", "traj plot scenarios/cannon_with_and_without_drag.json -o cannon.svg",
     "One SVG picture of three cannon shots: no drag, linear and quadratic drag."},
    {"plot", "traj plot scenarios/golf_slice.json --view top --equal -o slice.svg",
     "The slice seen from above (z against x), both axes on one scale."},
    {"sweep", "traj sweep scenarios/same_level_si.json --vary launch.angle=15:75:15",
     "Summaries (CSV) at launch angles 15, 30, 45, 60 and 75 degrees."},
    {"sweep", "traj sweep scenarios/rifle_308_g1.json --vary \"launch.speed=2600 ft/s,2700 ft/s\" --vary drag.bc=0.45,0.47",
     "A grid: two muzzle speeds times two ballistic coefficients, four rows."},
    {"aim", "traj aim scenarios/target_higher_si.json --target 150,20",
     "The low and the high elevation that hit a point 150 m downrange and 20 m up."},
    {"aim", "traj aim scenarios/rifle_308_g1.json --zero \"200 yd\"",
     "The elevation that zeroes the .308 rifle at 200 yd."},
    {"montecarlo", "traj montecarlo scenarios/golf_slice.json --samples 200 --seed 1 --vary-normal launch.angle=10.4,0.5",
     "Range and impact statistics of 200 drives whose launch angle is normal, sd 0.5 degrees."},
    {"montecarlo",
     "traj montecarlo scenarios/rifle_308_g1.json --samples 200 --vary-uniform \"launch.speed=2600 ft/s,2700 ft/s\" "
     "--samples-out samples.jsonl",
     "The same with a uniform muzzle speed, and every sample's summary written to samples.jsonl."},
    {"table", "traj table scenarios/rifle_308_g1.json --every \"100 yd\" --to \"1000 yd\"",
     "A range table of the .308 rifle: drop, windage, speed, energy and time every 100 yd."},
    {"table", "traj table scenarios/rifle_65cm_g7.json --every \"100 yd\" --columns x,drop_moa,windage_moa",
     "Only the columns of a scope's adjustments, in MOA."},
    {"schema", "traj schema --pretty -o traj-scenario.schema.json",
     "The JSON Schema of the scenario format, for an editor to check and complete scenario files."},
    {"schema", "traj schema | python3 -c 'import json, sys; print(len(json.load(sys.stdin)[\"properties\"]))'",
     "The number of top-level scenario keys the schema describes."},
    {"help", "traj help", "The subcommands, one line each."},
    {"help", "traj help sweep", "The options of traj sweep, as traj sweep --help prints them."},
};

constexpr ExitStatus kExitStatuses[] = {
    {kOk, "Success: the answer asked for."},
    {kInternal, "Internal error (a bug: please report it)."},
    {kInvalidInput, "Bad input or usage: one line on stderr names the JSON path, option or file:line."},
    {kIoError, "A file could not be read or written."},
    {kSomeFailed, "Some entries of a batch, sweep or Monte Carlo run failed (an error record each, in place)."},
    {kIncomplete, "Some runs ended before the answer (a limit of time or steps): a warning line each."},
    {kNoSolution, "aim found no solution, or a trajectory never reached the target plane."},
};

bool listed(const Command* sub) { return !sub->group_name().empty(); }  // `manpage` has no group

constexpr const char* kExamplesPath = TRAJ_EXAMPLES_DOCDIR;

// Where the examples run from: the installed directory beside this traj, else the source tree.
std::string examples_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path dir = (exe.parent_path() / TRAJ_EXAMPLES_FROM_BIN).lexically_normal();
    if (std::filesystem::is_directory(dir / "scenarios", ec)) return "in " + dir.string();
  }
  return "in the source tree, or " + std::string(kExamplesPath) + " of an installed traj";
}

// The lines after the heading (CLI11 puts the heading's callback text before them).
std::string examples_of(const std::string& subcommand) {
  std::string text;
  for (const Example& e : kExamples) {
    if (subcommand == e.subcommand) text += fmt::format("  {}\n      {}\n", e.command, e.what);
  }
  if (!text.empty()) text.pop_back();  // CLI11 ends the footer with a newline
  return text;
}

// --- roff ---------------------------------------------------------------------------
// Text for a line of its own: backslashes escaped, an option's or a minus sign's "-" as
// \- (a plain one may print as a hyphen), a line never starting as a request.
std::string roff(std::string_view text) {
  std::string out;
  char prev = ' ';
  for (const char c : text) {
    if (c == '\\') {
      out += "\\e";
    } else if (c == '-' && (prev == ' ' || prev == '-' || prev == '(' || prev == '\'' || prev == '"' ||
                            prev == ',' || prev == '[' || prev == '|')) {
      out += "\\-";
    } else {
      out += c;
    }
    prev = c;
  }
  if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out.insert(0, "\\&");
  return out;
}

std::string bold(std::string_view t) { return "\\fB" + roff(t) + "\\fR"; }
std::string italic(std::string_view t) { return "\\fI" + roff(t) + "\\fR"; }

// "\fB\-j\fR, \fB\-\-jobs\fR \fIUINT\fR" or "\fIscenarios\fR ...".
std::string option_tag(const OptionSpec& o) {
  std::string tag;
  if (o.positional) {
    tag = italic(o.positional_name);
  } else {
    const std::string& names = o.all_names;
    std::size_t start = 0;
    while (start <= names.size()) {
      const std::size_t comma = std::min(names.find(',', start), names.size());
      if (!tag.empty()) tag += ", ";
      tag += bold(names.substr(start, comma - start));
      start = comma + 1;
    }
    if (o.type_size != 0 && !o.type_name.empty()) tag += fmt::format(" {}", italic(o.type_name));
  }
  if (o.repeats) tag += " ...";
  return tag;
}

std::string option_text(const OptionSpec& o) {
  std::vector<std::string> notes;
  if (o.required) notes.push_back("required");
  for (const std::string& x : o.excludes) notes.push_back("not with " + x);
  for (const std::string& x : o.needs) notes.push_back("needs " + x);
  std::string text = o.description;
  for (std::size_t i = 0; i < notes.size(); ++i) text += (i == 0 ? " (" : "; ") + notes[i];
  if (!notes.empty()) text += ")";
  return roff(text);
}

std::string synopsis(const Command& sub) {
  const std::vector<OptionSpec> options = sub.options();
  std::string s = bold("traj") + " " + bold(sub.name());
  if (std::any_of(options.begin(), options.end(), [](const OptionSpec& o) { return !o.positional; })) {
    s += " [" + italic("OPTIONS") + "]";
  }
  for (const OptionSpec& p : options) {
    if (!p.positional) continue;
    const std::string arg = italic(p.positional_name) + (p.repeats ? " ..." : "");
    s += p.required ? " " + arg : " [" + arg + "]";
  }
  return s;
}

std::string manpage(const Command& app, const std::string& version) {
  std::vector<const Command*> subs = app.subcommands();
  std::erase_if(subs, [](const Command* s) { return !listed(s); });
  std::string m;
  m += ".\\\" traj(1), written by `traj manpage` from traj's command-line definitions: do not edit.\n";
  m += fmt::format(".TH TRAJ 1 \"\" \"{}\" \"User Commands\"\n", roff(version));
  m += ".SH NAME\ntraj \\- projectile trajectory calculator (closed forms, drag, spin, rockets)\n";
  m += ".SH SYNOPSIS\n";
  for (const Command* s : subs) m += ".br\n" + synopsis(*s) + "\n";
  m += ".br\n" + bold("traj") + " " + bold("--version") + "\n";
  m += ".SH DESCRIPTION\n";
  m += "traj computes the flight of a projectile from a scenario: a JSON object giving its body, launch, drag, "
       "spin, rocket motor, atmosphere and wind. Without drag it answers with the closed forms; otherwise it "
       "integrates the equations of motion. Scenarios come as files, JSON arrays or JSON Lines (also on "
       "standard input); results are CSV, JSON or SVG on standard output or in a file (\\fB\\-o\\fR).\n";
  m += ".PP\nNumbers without a unit are in the scenario's unit system (SI, or English with \\fB\"units\": "
       "\"english\"\\fR); any value may carry its unit: \\fB\"2650 ft/s\"\\fR, \\fB\"168 gr\"\\fR, \\fB\"100 yd\"\\fR. "
       "The scenario format is described in README.md beside the examples.\n";
  m += ".SH COMMANDS\n";
  for (const Command* s : subs) {
    m += ".SS " + bold("traj " + s->name()) + "\n";
    m += roff(s->description()) + "\n";
    for (const OptionSpec& o : s->options()) {
      m += ".TP\n" + option_tag(o) + "\n" + option_text(o) + "\n";
    }
  }
  m += ".SS " + bold("traj") + " itself\n";
  for (const OptionSpec& o : app.options()) m += ".TP\n" + option_tag(o) + "\n" + option_text(o) + "\n";
  m += ".SH EXIT STATUS\n";
  for (const ExitStatus& e : kExitStatuses) m += fmt::format(".TP\n.B {}\n{}\n", e.code, roff(e.meaning));
  m += ".SH EXAMPLES\n";
  m += fmt::format("The examples run in the directory of \\fIscenarios/\\fR and the \\fIdata/\\fR they read: "
                   "the source tree, or \\fI{0}\\fR of the installation (\\fI/usr/{0}\\fR from the Debian "
                   "package). Those writing a file need a copy of it:\n",
                   roff(kExamplesPath));
  m += fmt::format(".PP\n.RS 4\n.EX\ncp \\-r /usr/{} traj\\-examples && cd traj\\-examples\n.EE\n.RE\n",
                   roff(kExamplesPath));
  for (const Example& e : kExamples) {
    m += fmt::format(".PP\n{}\n.PP\n.RS 4\n.EX\n{}\n.EE\n.RE\n", roff(e.what), roff(e.command));
  }
  m += ".SH FILES\n.TP\n" + italic(kExamplesPath) +
       "\nThe example scenarios (\\fIscenarios/\\fR) with the motor files and drag tables they read "
       "(\\fIdata/\\fR).\n";
  m += ".SH SEE ALSO\n" + bold("traj help") + " " + italic("SUBCOMMAND") + ", " + bold("traj") + " " +
       italic("SUBCOMMAND") + " " + bold("--help") + ": the same options, in the terminal.\n";
  return m;
}

}  // namespace

std::span<const Example> examples() { return kExamples; }
std::span<const ExitStatus> exit_statuses() { return kExitStatuses; }

void add_help_footers(Command& app) {
  for (Command* s : app.subcommands()) {
    if (!listed(s)) continue;
    std::string lines = examples_of(s->name());
    if (lines.empty()) continue;
    s->footer(std::move(lines));
    // Only when the help is printed:
    s->footer(std::function<std::string()>([]() { return "Examples (" + examples_dir() + "):"; }));
  }
  std::string codes = "Exit status:\n";
  for (const ExitStatus& e : kExitStatuses) codes += fmt::format("  {}  {}\n", e.code, e.meaning);
  codes.pop_back();
  app.footer(codes);
}

Action setup_manpage(Command& app) {
  auto* sub = app.add_subcommand("manpage", "Write the manual page traj(1) (roff)");
  sub->group("");  // hidden: not in the help, not a "did you mean"
  struct Options {
    std::string output;
    bool examples = false;
  };
  auto opt = std::make_shared<Options>();
  add_output_option(*sub, opt->output, "Write the page");
  sub->add_flag("--examples", opt->examples, "Only the examples' command lines, one a line");
  return [&app, sub, opt]() {
    if (!sub->parsed()) return -1;
    std::string text;
    if (opt->examples) {
      for (const Example& e : kExamples) text += std::string(e.command) + "\n";
    } else {
      text = manpage(app, app.version());
    }
    write_output(opt->output, text);
    return static_cast<int>(kOk);
  };
}

}  // namespace traj::cli
