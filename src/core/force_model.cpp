#include "force_model.hpp"

#include <algorithm>
#include <cmath>

namespace traj {

ForceModel body_drag_model(const DragDef& def, const BodyDef& body) {
  return std::visit(Overloaded{[&](const LinearDrag& d) { return ForceModel(DragForce(d, body.area, body.diameter)); },
                               [&](const QuadraticDrag& d) { return ForceModel(DragForce(d, body.area, body.diameter)); },
                               [&](const StandardDrag& d) { return ForceModel(StandardDragForce(d, body.diameter)); }},
                    def.model);
}

template <class T>
SystemT<T>::SystemT(const Problem& p)
  requires(!kIsLanes<T>)
    : gravity_(p.gravity), cd_scale_(p.drag ? p.drag->cd_scale : 1.0), constant_air_(p.atmosphere.model == AtmosphereModel::constant),
      air_(p.atmosphere.constant), atmosphere_{p.atmosphere}, wind_varies_(p.wind.varies()), wind_{p.wind},
      wind_u_(p.wind.velocity) {
  // A device replacing the body drag takes the body's drag model with it (below).
  const bool replaced = std::any_of(p.recovery.begin(), p.recovery.end(),
                                    [](const RecoveryDevice& d) { return d.replaces_body_drag; }) &&
                        p.drag && !std::holds_alternative<StandardDrag>(p.drag->model);
  if (p.drag && !magnus_owns_drag(p) && !replaced) forces_.push_back(body_drag_model(*p.drag, p.body));
  if (p.spin) forces_.emplace_back(MagnusForce(p));
  if (p.rocket) add_rocket(p, forces_, breakpoints_, guide_.value);
  guided_ = guide_.value.has_value();
  if (p.mass_rate) {
    forces_.emplace_back(MassRateForce{*p.mass_rate});
    breakpoints_.push_back(p.mass_rate->duration);
  }
  if (p.rocket && p.rocket->ejection_delay) {
    ejection_ = last_burnout_time(*p.rocket) + *p.rocket->ejection_delay;
    breakpoints_.push_back(ejection_);
  }
  if (!p.recovery.empty()) {
    // Ramped out as the replacing device inflates (a standard drag function is never replaced: `replaced`).
    std::optional<DragForce> body;
    if (replaced && !magnus_owns_drag(p)) {
      if (const auto* q = std::get_if<QuadraticDrag>(&p.drag->model)) body.emplace(*q, p.body.area, p.body.diameter);
      if (const auto* lin = std::get_if<LinearDrag>(&p.drag->model)) body.emplace(*lin, p.body.area, p.body.diameter);
    }
    forces_.emplace_back(RecoveryForce(p.recovery, std::move(body)));
    // Deployments at a known time: in the mode from the start.
    launch_mode_.deployed_at.assign(p.recovery.size(), kNever);
    for (std::size_t i = 0; i < p.recovery.size(); ++i) {
      const RecoveryDevice& d = p.recovery[i];
      const double at = d.kind == DeployKind::time                           ? d.time + d.delay
                        : d.kind == DeployKind::ejection && ejection_ < kNever ? ejection_ + d.delay
                                                                               : kNever;
      if (at < kNever) apply(launch_mode_, Deployed{i, at, d.inflation_time});
    }
  }
  if (p.has_coriolis()) forces_.emplace_back(CoriolisForce(*p.earth));
  std::sort(breakpoints_.begin(), breakpoints_.end());
  for (const ForceModel& f : forces_) {
    std::visit(
        [&](const auto& m) {
          if constexpr (requires { m.has_rows(); }) has_rows_ = has_rows_ || m.has_rows();
        },
        f);
  }
  const auto* cl = p.spin ? std::get_if<ConstantCl>(&p.spin->model) : nullptr;
  if (plain_drag(p)) {
    const double rho = p.atmosphere.constant.density;
    if (const auto* lin = std::get_if<LinearDrag>(&p.drag->model)) {
      fast_ = Fast::drag;
      lin_ = lin->k * cd_scale_;
    } else if (const auto* q = std::get_if<QuadraticDrag>(&p.drag->model)) {
      if (const auto* c = std::get_if<ConstantCd>(&q->cd)) {
        fast_ = Fast::drag;
        quad_ = 0.5 * rho * p.body.area * c->cd * cd_scale_;
      }
    }
    if (fast_ == Fast::drag && cl) {
      // A constant C_L makes the lift independent of the spin rate: only its sign matters.
      fast_ = Fast::drag_lift;
      lift_ = (0.5 * rho * p.body.area * cl->cl * (p.spin->rate > 0 ? 1.0 : -1.0)) * p.spin->axis;
    }
  }
}

template <class T>
bool SystemT<T>::plain_drag(const Problem& p) {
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

template <class T>
const RecoveryForce* SystemT<T>::recovery() const
  requires(!kIsLanes<T>)
{
  for (const ForceModel& f : forces_)
    if (const auto* r = std::get_if<RecoveryForce>(&f)) return r;
  return nullptr;
}

template <class T>
double SystemT<T>::row_fraction(const StateVec& a, const StateVec& b) const
  requires(!kIsLanes<T>)
{
  const auto inputs = [&](const StateVec& x) {
    ForceInputs in{};
    in.r = x.segment<3>(0);
    in.v = x.segment<3>(3);
    in.mass = x[kMass];
    in.v_rel = in.v - wind_at(in.r);
    in.speed_rel = in.v_rel.norm();
    in.air = air_at(in.r[1]);
    return in;
  };
  const ForceInputs ia = inputs(a), ib = inputs(b);
  double s = 1.0;
  for (const ForceModel& f : forces_) {
    std::visit(
        [&](const auto& m) {
          if constexpr (requires { m.row_fraction(ia, ib); }) s = std::min(s, m.row_fraction(ia, ib));
        },
        f);
  }
  return s;
}

template <class T>
double SystemT<T>::mach(const StateVec& x) const
  requires(!kIsLanes<T>)
{
  const double y = x[kPosY];
  const Vec3 v_rel = x.segment<3>(3) - (wind_varies_ ? wind_.value.at(x.segment<3>(0)) : wind_u_);
  const double c = constant_air_ ? air_.speed_of_sound : atmosphere_.value.at(y).speed_of_sound;
  return v_rel.norm() / c;
}

// The out-of-line members, for one trajectory (each member, not the class:
// clang 14 would instantiate the lanes-only members of an explicitly
// instantiated class despite their constraints).
template SystemT<double>::SystemT(const Problem&);
template bool SystemT<double>::plain_drag(const Problem&);
template const RecoveryForce* SystemT<double>::recovery() const;
template double SystemT<double>::mach(const StateVec&) const;
template double SystemT<double>::row_fraction(const StateVec&, const StateVec&) const;

}  // namespace traj
