// Values far outside their field's plausible range: a warning each (the
// answer is still computed). The ranges, one row each, are listed in
// docs/scenario-format.md "Exit codes and warnings".
#include <optional>
#include <string_view>
#include <variant>

#include <fmt/format.h>

#include "json_reader.hpp"
#include "scenario_derive.hpp"

namespace traj::io::detail {

namespace {

struct PlausibleRange {
  std::string_view path;
  Dim dim;
  double lo, hi;  // SI
  // The value in SI; none when the scenario does not have it.
  std::optional<double> (*value)(const Problem& p);
  std::string_view why;  // what a value outside suggests
};

constexpr double kInch = 0.0254;                 // m
constexpr double kLbPerIn2 = 0.45359237 / (kInch * kInch);  // kg/m^2

const QuadraticDrag* quadratic(const Problem& p) { return p.drag ? std::get_if<QuadraticDrag>(&p.drag->model) : nullptr; }

constexpr PlausibleRange kRanges[] = {
    {"launch.sight_height", Dim::length, 0.0, 6 * kInch,
     [](const Problem& p) -> std::optional<double> { return p.sight.height; }, "a scope sits 1.5 to 3 in above the bore"},
    {"atmosphere.pressure", Dim::pressure, 300e2, 1100e2,
     [](const Problem& p) -> std::optional<double> {
       if (p.atmosphere.model != AtmosphereModel::constant) return std::nullopt;
       return p.atmosphere.constant.pressure;
     },
     "the air at the surface is 300 to 1100 hPa: an inHg value given as hPa, or the reverse?"},
    {"atmosphere.temperature", Dim::temperature, 273.15 - 70.0, 273.15 + 60.0,
     [](const Problem& p) -> std::optional<double> {
       if (p.atmosphere.model != AtmosphereModel::constant) return std::nullopt;
       return p.atmosphere.constant.temperature;
     },
     "outside the air temperatures of the Earth's surface (degF given as degC?)"},
    {"drag.bc", Dim::areal_density, 0.05 * kLbPerIn2, 4.0 * kLbPerIn2,
     [](const Problem& p) -> std::optional<double> {
       const auto* sd = p.drag ? std::get_if<StandardDrag>(&p.drag->model) : nullptr;
       if (!sd) return std::nullopt;
       return sd->bc;
     },
     "bullets have 0.1 to 1 lb/in^2, artillery shells up to about 3"},
    {"drag.cd", Dim::none, 0.0, 3.0,
     [](const Problem& p) -> std::optional<double> {
       const QuadraticDrag* q = quadratic(p);
       const auto* c = q ? std::get_if<ConstantCd>(&q->cd) : nullptr;
       if (!c) return std::nullopt;
       return c->cd;
     },
     "a sphere has 0.1 to 0.5, a flat plate about 1.2, a parachute up to 2.5"},
    {"gravity", Dim::acceleration, 1.0, 30.0, [](const Problem& p) -> std::optional<double> { return p.gravity; },
     "the Moon has 1.6 m/s^2, the Earth 9.8, Jupiter 24.8"},
};

}  // namespace

void note_implausible(const Checker& c, Scenario& s) {
  for (const PlausibleRange& r : kRanges) {
    const std::optional<double> v = r.value(s.problem);
    if (!v || (*v >= r.lo && *v <= r.hi)) continue;
    s.warnings.push_back(fmt::format("{}: {} is outside the plausible {} to {} ({}); computed as given",
                                     join_path(c.prefix, r.path), c.show(*v, r.dim), c.show(r.lo, r.dim),
                                     c.show(r.hi, r.dim), r.why));
  }
}

}  // namespace traj::io::detail
