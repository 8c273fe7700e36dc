// The derivation of the scenario's "spin" object (Magnus lift).
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "scenario_derive.hpp"
#include "scenario_table.hpp"

namespace traj::io::detail {

namespace {

LiftModel parse_model(const Checker& c, const std::string& name) {
  if (name == "kutta_sphere") return KuttaSphereLift{};
  if (name == "kutta_cylinder") return KuttaCylinderLift{};
  if (name == "cl") return ConstantCl{};
  if (name == "nathan") return NathanLift{};
  if (name == "sawicki") return SawickiLift{};
  if (name == "ferguson") return FergusonLift{};
  const std::string hint = closest(name, {"kutta_sphere", "kutta_cylinder", "cl", "nathan", "sawicki", "ferguson"});
  c.fail("spin.model", hint.empty()
                           ? fmt::format("unknown model \"{}\" (expected kutta_sphere, kutta_cylinder, cl, nathan, "
                                         "sawicki or ferguson)",
                                         name)
                           : fmt::format("unknown model \"{}\" (did you mean \"{}\"?)", name, hint));
}

}  // namespace

void derive_spin(const Checker& c, const SpinValues& s, Problem& p) {
  if (!s.present) return;
  SpinDef def;
  def.rate = c.required("spin.rate", s.rate);  // signed: negative is topspin about +z

  if (s.axis) {
    const double n = s.axis->norm();
    if (!(n > 0.0) || !std::isfinite(n)) c.fail("spin.axis", "must be a non-zero, finite vector");
    def.axis = *s.axis / n;
  }

  if (!s.model) {
    c.fail("spin.model",
           "required: kutta_sphere or kutta_cylinder (the book's ideal-flow lift, several times too large for real "
           "balls), cl (a constant C_L, give spin.cl), nathan or sawicki (baseball fits), ferguson (golf fit)");
  }
  const std::string& name = *s.model;
  def.model = parse_model(c, name);
  if (auto* cl = std::get_if<ConstantCl>(&def.model)) {
    if (!s.cl) c.fail("spin.cl", "required with model \"cl\" (the constant lift coefficient)");
    cl->cl = *s.cl;
    c.positive("spin.cl", cl->cl, Dim::none);
  } else if (s.cl) {
    c.fail("spin.cl", fmt::format("only used with model \"cl\" (model is \"{}\")", name));
  }

  if (s.decay_time) {
    c.positive("spin.decay_time", *s.decay_time, Dim::time);
    def.decay_time = *s.decay_time;
  }

  if (s.use_model_cd && !lift_model_has_cd(def.model)) {
    c.fail("spin.use_model_cd",
           fmt::format("only used with a model that has a C_D fit (nathan, ferguson), not \"{}\"", name));
  }
  def.use_model_cd = or_default(s.use_model_cd, key("spin.use_model_cd"));
  if (lift_model_has_cd(def.model) && def.use_model_cd && p.drag && !std::holds_alternative<QuadraticDrag>(p.drag->model)) {
    c.fail("spin.model", fmt::format("\"{}\" sets C_D, which needs quadratic drag (drag.cd or drag.cd_table), not "
                                     "{}; or set spin.use_model_cd to false",
                                     name, std::holds_alternative<LinearDrag>(p.drag->model) ? "drag.linear" : "drag.model"));
  }

  if (p.body.diameter == 0.0) {
    c.fail("body.diameter", fmt::format("required by spin.model \"{}\" (or give body.radius or body.area)", name));
  }
  if (std::holds_alternative<KuttaCylinderLift>(def.model) && p.body.length == 0.0) {
    c.fail("body.length", "required by spin.model \"kutta_cylinder\" (the cylinder's length)");
  }
  p.spin = def;
}

}  // namespace traj::io::detail
