// traj terminal: terminal velocity of a body in free fall, from the command line.
//   traj terminal --units english --weight 0.32 --area 0.045 --cd 0.5
#include <cmath>
#include <iterator>
#include <memory>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "usage.hpp"
#include "traj/io/error.hpp"
#include "traj/io/units.hpp"
#include "traj/io/writers.hpp"
#include "traj/terminal.hpp"

namespace traj::cli {

namespace {
struct TerminalOptions {
  std::string units = "si";
  std::string mass, weight, diameter, area, cd, linear, density, viscosity, gravity;
  std::string format = "json";
};

std::optional<double> quantity(const std::string& text, io::Dim d, io::UnitSystem u, const char* flag) {
  if (text.empty()) return std::nullopt;
  return io::parse_quantity(text, d, u, flag);
}

double positive(std::optional<double> v, const char* flag, const std::string& raw) {
  if (!(*v > 0.0)) throw io::InputError(fmt::format("{}: must be > 0, got {}", flag, raw));
  return *v;
}

int run(const TerminalOptions& o) {
  using io::Dim;
  const io::UnitSystem u = o.units == "english" ? io::UnitSystem::english : io::UnitSystem::si;
  TerminalInput in;
  in.gravity = quantity(o.gravity, Dim::acceleration, u, "--gravity")
                   .value_or(u == io::UnitSystem::english ? io::to_si(32.2, Dim::acceleration, u) : 9.8);
  positive(in.gravity, "--gravity", o.gravity);
  if (o.mass.empty() == o.weight.empty()) throw io::InputError("give exactly one of --mass, --weight");
  if (!o.mass.empty()) {
    in.mass = positive(quantity(o.mass, Dim::mass, u, "--mass"), "--mass", o.mass);
  } else {
    in.mass = positive(quantity(o.weight, Dim::force, u, "--weight"), "--weight", o.weight) / in.gravity;
  }
  if (!o.diameter.empty()) {
    in.diameter = positive(quantity(o.diameter, Dim::length, u, "--diameter"), "--diameter", o.diameter);
    in.area = std::numbers::pi * in.diameter * in.diameter / 4.0;
  }
  if (!o.area.empty()) {
    in.area = positive(quantity(o.area, Dim::area, u, "--area"), "--area", o.area);
    if (in.diameter == 0.0) in.diameter = std::sqrt(4.0 * in.area / std::numbers::pi);
  }
  if (o.cd.empty() == o.linear.empty()) throw io::InputError("give exactly one of --cd, --linear");
  if (!o.linear.empty()) {
    in.drag.model = LinearDrag{positive(quantity(o.linear, Dim::mass_rate, u, "--linear"), "--linear", o.linear)};
  } else {
    if (in.area == 0.0) throw io::InputError("--cd needs --area or --diameter");
    if (o.cd == "smooth_sphere") {
      in.drag.model = QuadraticDrag{SmoothSphereCd{}};
    } else {
      in.drag.model = QuadraticDrag{ConstantCd{positive(quantity(o.cd, Dim::none, u, "--cd"), "--cd", o.cd)}};
    }
  }
  in.air.density = quantity(o.density, Dim::density, u, "--density")
                       .value_or(u == io::UnitSystem::english ? io::to_si(0.00237, Dim::density, u) : 1.225);
  positive(in.air.density, "--density", o.density);
  if (!o.viscosity.empty()) {
    in.air.viscosity = positive(quantity(o.viscosity, Dim::dynamic_viscosity, u, "--viscosity"), "--viscosity", o.viscosity);
  }
  const double vt = terminal_velocity(in);
  if (!std::isfinite(vt)) throw io::InputError("terminal velocity out of range for these inputs");
  const double sys = io::from_si(vt, Dim::speed, u);
  std::string out;
  if (o.format == "csv") {
    out = "terminal_velocity,unit,mph,km_h\n";
    io::append_number(out, sys, "");
    out += fmt::format(",{},", io::unit_symbol(Dim::speed, u));
    io::append_number(out, vt / 0.44704, "");
    out += ',';
    io::append_number(out, vt * 3.6, "");
    out += '\n';
  } else {
    io::JsonWriter j(out);
    j.begin_object().field("terminal_velocity", sys).field("unit", io::unit_symbol(Dim::speed, u));
    j.field("mph", vt / 0.44704).field("km_h", vt * 3.6).end_object();
    out += '\n';
  }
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
  sub->add_option("--density", opt->density, "Air density (default 1.225 kg/m^3 | 0.00237 slug/ft^3)");
  sub->add_option("--viscosity", opt->viscosity, "Dynamic viscosity for Re (default 1.7894e-5 Pa*s)");
  sub->add_option("--gravity", opt->gravity, "Gravity (default 9.8 m/s^2 | 32.2 ft/s^2)");
  sub->add_option("--format", opt->format, "json or csv")->check(one_of({"json", "csv"}));
  add_precision_option(*sub);
  add_pretty_option(*sub);
  return [sub, opt]() { return sub->parsed() ? run(*opt) : -1; };
}

}  // namespace traj::cli
