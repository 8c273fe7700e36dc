#include "force_model.hpp"

#include <algorithm>
#include <cmath>

namespace traj {

// In this file rather than forces/drag.cpp so that eval_general's flatten
// inlines it into the one pass (drag is the force of most trajectories).
DragForce::DragForce(const DragDef& def, double area, double diameter)
    : def_(def), half_area_(0.5 * area), diameter_(diameter) {
  if (const auto* lin = std::get_if<LinearDrag>(&def_.model)) {
    kind_ = Kind::linear;
    k_ = lin->k;
  } else if (const auto* c = std::get_if<ConstantCd>(&std::get<QuadraticDrag>(def_.model).cd)) {
    kind_ = Kind::constant_cd;
    k_ = half_area_ * c->cd;
  } else {
    kind_ = Kind::cd_of_flow;
  }
}

void DragForce::apply(const ForceInputs& in, ForceSum& sum, Diagnostics* diag) const {
  // Quadratic drag -1/2 rho |v| v A Cd: magnitude 1/2 rho v^2 A Cd against the relative velocity.
  switch (kind_) {
    case Kind::linear:
      sum.drag -= k_ * in.v_rel;
      return;
    case Kind::constant_cd:
      sum.drag -= (in.air.density * in.speed_rel * k_) * in.v_rel;
      break;
    case Kind::cd_of_flow: {
      const double re = reynolds(in.speed_rel, diameter_, in.air.kinematic_viscosity());
      const double cd = cd_at(std::get<QuadraticDrag>(def_.model).cd, re, in.speed_rel / in.air.speed_of_sound);
      sum.drag -= (in.air.density * in.speed_rel * half_area_ * cd) * in.v_rel;
      if (diag) {
        diag->reynolds = re;
        diag->cd = cd;
      }
      return;
    }
  }
  if (diag) {
    diag->reynolds = reynolds(in.speed_rel, diameter_, in.air.kinematic_viscosity());
    diag->cd = k_ / half_area_;
  }
}

System::System(const Problem& p)
    : gravity_(p.gravity),
      atmosphere_(p.atmosphere),
      constant_air_(p.atmosphere.model == AtmosphereModel::constant),
      wind_(p.wind),
      wind_varies_(p.wind.varies()),
      cd_scale_(p.drag ? p.drag->cd_scale : 1.0) {
  // A device replacing the body drag takes the body's drag model with it (below).
  const bool replaced = std::any_of(p.recovery.begin(), p.recovery.end(),
                                    [](const RecoveryDevice& d) { return d.replaces_body_drag; }) &&
                        p.drag && !std::holds_alternative<StandardDrag>(p.drag->model);
  if (p.drag && !magnus_owns_drag(p) && !replaced) {
    if (const auto* sd = std::get_if<StandardDrag>(&p.drag->model)) {
      forces_.emplace_back(StandardDragForce(*sd, p.body.diameter));
    } else {
      forces_.emplace_back(DragForce(*p.drag, p.body.area, p.body.diameter));
    }
  }
  if (p.spin) forces_.emplace_back(MagnusForce(p));
  if (p.rocket) add_rocket(p, forces_, breakpoints_, guide_);
  if (p.mass_rate) {
    forces_.emplace_back(MassRateForce{*p.mass_rate});
    breakpoints_.push_back(p.mass_rate->duration);
  }
  if (p.rocket && p.rocket->ejection_delay) {
    ejection_ = last_burnout_time(*p.rocket) + *p.rocket->ejection_delay;
    breakpoints_.push_back(ejection_);
  }
  if (!p.recovery.empty()) {
    // Ramped out as the replacing device inflates.
    std::optional<DragForce> body;
    if (replaced && p.drag && !magnus_owns_drag(p)) body.emplace(*p.drag, p.body.area, p.body.diameter);
    forces_.emplace_back(RecoveryForce(p.recovery, std::move(body)));
    // Deployments at a known time: from the start.
    for (std::size_t i = 0; i < p.recovery.size(); ++i) {
      const RecoveryDevice& d = p.recovery[i];
      if (d.kind == DeployKind::time) deploy(i, d.time + d.delay);
      if (d.kind == DeployKind::ejection && ejection_ < kNever) deploy(i, ejection_ + d.delay);
    }
  }
  if (p.has_coriolis()) forces_.emplace_back(CoriolisForce(*p.earth));
  std::sort(breakpoints_.begin(), breakpoints_.end());
  const auto* cl = p.spin ? std::get_if<ConstantCl>(&p.spin->model) : nullptr;
  if (plain_drag(p)) {
    if (const auto* lin = std::get_if<LinearDrag>(&p.drag->model)) {
      fast_ = Fast::drag;
      lin_ = lin->k * cd_scale_;
    } else if (const auto* q = std::get_if<QuadraticDrag>(&p.drag->model)) {
      if (const auto* c = std::get_if<ConstantCd>(&q->cd)) {
        fast_ = Fast::drag;
        quad_ = 0.5 * atmosphere_.constant.density * p.body.area * c->cd * cd_scale_;
      }
    }
    if (fast_ == Fast::drag && cl) {
      // A constant C_L makes the lift independent of the spin rate: only its sign matters.
      fast_ = Fast::drag_lift;
      lift_ = (0.5 * atmosphere_.constant.density * p.body.area * cl->cl * (p.spin->rate > 0 ? 1.0 : -1.0)) *
              p.spin->axis;
    }
  }
}

bool System::plain_drag(const Problem& p) {
  // Plain drag (and a constant-C_L lift) as the only forces, in constant air
  // and a uniform wind, on a non-rotating Earth (no rocket: no launch guide).
  const auto* cl = p.spin ? std::get_if<ConstantCl>(&p.spin->model) : nullptr;
  const bool lift_ok = !p.spin || (cl && p.spin->rate != 0.0 && p.body.area > 0.0);
  if (!p.drag || !p.recovery.empty() || p.rocket || p.mass_rate || !lift_ok ||
      p.atmosphere.model != AtmosphereModel::constant || p.wind.varies() || p.has_coriolis()) {
    return false;
  }
  if (std::holds_alternative<LinearDrag>(p.drag->model)) return true;
  const auto* q = std::get_if<QuadraticDrag>(&p.drag->model);
  return q && std::holds_alternative<ConstantCd>(q->cd);
}

const RecoveryForce* System::recovery() const {
  for (const ForceModel& f : forces_)
    if (const auto* r = std::get_if<RecoveryForce>(&f)) return r;
  return nullptr;
}

void System::add_breakpoint(double t) {
  breakpoints_.insert(std::upper_bound(breakpoints_.begin(), breakpoints_.end(), t), t);
}

void System::deploy(std::size_t i, double t) {
  for (ForceModel& f : forces_) {
    if (auto* r = std::get_if<RecoveryForce>(&f)) {
      r->deploy(i, t);
      add_breakpoint(t);
      const double ti = r->devices()[i].inflation_time;
      if (ti > 0.0) add_breakpoint(t + ti);
    }
  }
}

StateVec System::eval(double t, const StateVec& x, Diagnostics* diag, bool left) const {
  if (!diag) {
    switch (fast_) {
      case Fast::drag: return simple_drag<false>(x);
      case Fast::drag_lift: return simple_drag<true>(x);
      case Fast::none: break;
    }
  }
  return eval_general(t, x, diag, left);
}

// One pass with the models' apply() inlined (flatten: measured ~25% fewer
// instructions per evaluation than a call per model), a single division by
// the mass and direct stores.
[[gnu::flatten]] StateVec System::eval_general(double t, const StateVec& x, Diagnostics* diag, bool left) const {
  ForceInputs in;
  in.t = t;
  in.left = left;
  in.r = x.segment<3>(0);
  in.v = x.segment<3>(3);
  in.mass = x[6];
  in.v_rel = in.v - (wind_varies_ ? wind_.at(in.r) : wind_.velocity);
  in.speed_rel = in.v_rel.norm();
  in.air = constant_air_ ? atmosphere_.constant : atmosphere_.at(in.r.y());

  if (diag) diag->mach = in.speed_rel / in.air.speed_of_sound;
  ForceSum sum;
  for (const ForceModel& f : forces_) {
    std::visit([&](const auto& model) { model.apply(in, sum, diag); }, f);
  }
  // The one place DragDef::cd_scale acts: on the body's drag of whichever model.
  const Vec3 force = sum.force + cd_scale_ * sum.drag;
  if (diag) diag->cd *= cd_scale_;
  const double inv_m = 1.0 / in.mass;
  StateVec dx;
  dx[0] = in.v[0];
  dx[1] = in.v[1];
  dx[2] = in.v[2];
  dx[3] = force[0] * inv_m + sum.acceleration[0];
  dx[4] = force[1] * inv_m + sum.acceleration[1] - gravity_;
  dx[5] = force[2] * inv_m + sum.acceleration[2];
  dx[6] = sum.mass_rate;
  dx[7] = 0.0;
  if (guide_) {
    Vec3 a = dx.segment<3>(3), v = in.v;
    guide_->constrain(t, in.r, a, v);
    dx.segment<3>(0) = v;
    dx.segment<3>(3) = a;
  }
  return dx;
}

double System::mach(const StateVec& x) const {
  const double y = x[1];
  const Vec3 v_rel = x.segment<3>(3) - (wind_varies_ ? wind_.at(x.segment<3>(0)) : wind_.velocity);
  const double c = constant_air_ ? atmosphere_.constant.speed_of_sound : atmosphere_.at(y).speed_of_sound;
  return v_rel.norm() / c;
}

Diagnostics System::diagnostics(double t, const StateVec& x, bool left) const {
  Diagnostics d;
  eval(t, x, &d, left);
  return d;
}

}  // namespace traj
