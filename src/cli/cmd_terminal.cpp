// traj terminal: terminal velocity of a body in free fall, from the command line.
//   traj terminal --units english --weight 0.32 --area 0.045 --cd 0.5
#include <cmath>
#include <memory>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "usage.hpp"
#include "traj/io/error.hpp"
#include "traj/io/scenario.hpp"
#include "traj/io/scenario_keys.hpp"
#include "traj/io/units.hpp"
#include "traj/io/answers.hpp"
#include "traj/terminal.hpp"

namespace traj::cli {

namespace {
struct TerminalOptions {
  std::string units = "si";
  std::string mass, weight, diameter, area, cd, linear, density, viscosity, gravity;
  std::string format = "json";
};

// Each option is the --set of one scenario key: the question is a scenario
// (a body let go at rest) and derive() supplies its defaults and checks, as
// for any scenario file; a message names the option instead of the key.
struct Flag {
  const char* option;
  const char* key;
  std::string TerminalOptions::*text;
};
constexpr Flag kFlags[] = {
    {"--gravity", "gravity", &TerminalOptions::gravity},
    {"--mass", "body.mass", &TerminalOptions::mass},
    {"--weight", "body.weight", &TerminalOptions::weight},
    {"--diameter", "body.diameter", &TerminalOptions::diameter},
    {"--area", "body.area", &TerminalOptions::area},
    {"--cd", "drag.cd", &TerminalOptions::cd},
    {"--linear", "drag.linear", &TerminalOptions::linear},
    {"--density", "atmosphere.density", &TerminalOptions::density},
    {"--viscosity", "atmosphere.viscosity", &TerminalOptions::viscosity},
};
constexpr std::string_view kSource = "terminal";

// "terminal: body.mass: must be > 0, got -1 kg" as "--mass: must be > 0, got -1 kg".
std::string option_message(std::string_view what) {
  if (what.starts_with(kSource) && what.substr(kSource.size()).starts_with(": ")) what.remove_prefix(kSource.size() + 2);
  for (const Flag& f : kFlags) {
    const std::string_view key = f.key;
    if (what.starts_with(key) && what.substr(key.size()).starts_with(": ")) {
      return fmt::format("{}{}", f.option, what.substr(key.size()));
    }
  }
  return std::string(what);
}

// An option's help with its key's default, as the schema words it.
std::string with_default(std::string_view what, std::string_view key) {
  return fmt::format("{} (default {})", what, io::find_scenario_key(key)->fallback);
}

Problem terminal_problem(const TerminalOptions& o) {
  // What the options say together; derive() checks each value.
  if (o.mass.empty() == o.weight.empty()) throw io::InputError("give exactly one of --mass, --weight");
  if (o.cd.empty() == o.linear.empty()) throw io::InputError("give exactly one of --cd, --linear");
  if (!o.cd.empty() && o.area.empty() && o.diameter.empty()) throw io::InputError("--cd needs --area or --diameter");
  std::vector<io::Override> set{{"units", o.units}, {"launch.speed", "0"}};
  for (const Flag& f : kFlags)
    if (!(o.*f.text).empty()) set.push_back({f.key, o.*f.text});
  try {
    return io::parse_scenarios("{}", io::SourceInfo{std::string(kSource), ""}, set).at(0).problem;
  } catch (const io::InputError& e) {
    throw io::InputError(option_message(e.what()));
  }
}

int run(const TerminalOptions& o) {
  const io::UnitSystem u = o.units == "english" ? io::UnitSystem::english : io::UnitSystem::si;
  const Problem p = terminal_problem(o);
  TerminalInput in;
  in.mass = p.body.mass;
  in.gravity = p.gravity;
  in.area = p.body.area;
  in.diameter = p.body.diameter;
  in.drag = *p.drag;
  in.air = p.atmosphere.at(p.launch.position.y());
  const double vt = terminal_velocity(in);
  if (!std::isfinite(vt)) throw io::InputError("terminal velocity out of range for these inputs");
  std::string out;
  io::append_terminal(out, vt, u, o.format == "csv");
  write_output("", out);
  return kOk;
}
}  // namespace

Action setup_terminal(Command& app) {
  auto* sub = app.add_subcommand("terminal", "Terminal velocity of a falling body: sqrt(2 m g / (Cd rho A)) or m g / k");
  auto opt = std::make_shared<TerminalOptions>();
  sub->add_option("--units", opt->units, "si or english: the system of bare numbers and of the output")
      ->check(one_of({"si", "english"}));
  sub->add_option("--mass", opt->mass, "Mass (kg | slug, or with a unit)");
  sub->add_option("--weight", opt->weight, "Weight (N | lb, or with a unit); mass = weight / g");
  auto* diameter = sub->add_option("--diameter", opt->diameter, "Diameter (m | ft); area = pi d^2 / 4");
  sub->add_option("--area", opt->area, "Reference area (m^2 | ft^2), instead of --diameter")->excludes(diameter);
  sub->add_option("--cd", opt->cd, "Drag coefficient, or smooth_sphere for Cd(Re)");
  sub->add_option("--linear", opt->linear, "Linear drag coefficient k (kg/s | slug/s) instead of --cd");
  sub->add_option("--density", opt->density, with_default("Air density", "atmosphere.density"));
  sub->add_option("--viscosity", opt->viscosity, with_default("Dynamic viscosity for Re", "atmosphere.viscosity"));
  sub->add_option("--gravity", opt->gravity, with_default("Gravity", "gravity"));
  sub->add_option("--format", opt->format, "json or csv")->check(one_of({"json", "csv"}));
  add_precision_option(*sub);
  add_pretty_option(*sub, &opt->format);
  return [sub, opt]() { return sub->parsed() ? run(*opt) : -1; };
}

}  // namespace traj::cli
