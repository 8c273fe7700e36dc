#include "forces/recovery.hpp"

#include <algorithm>

namespace traj {

RecoveryForce::RecoveryForce(std::vector<RecoveryDevice> devices, std::optional<DragForce> body)
    : devices_(std::move(devices)), body_(std::move(body)) {}

double RecoveryForce::opened(std::size_t i, double t0, double t, bool left) const {
  if (t < t0 || (left && t == t0)) return 0.0;
  const double ti = devices_[i].inflation_time;
  if (ti <= 0.0) return 1.0;
  return std::min(1.0, (t - t0) / ti);
}

void RecoveryForce::apply(const ForceInputs& in, ForceSum& sum, Diagnostics* diag) const {
  double cd_area = 0.0, body_left = 1.0;
  for (std::size_t i = 0; i < devices_.size(); ++i) {
    const double f = opened(i, in.mode->deployed_at[i], in.t, in.left);
    cd_area += f * devices_[i].cd_area;
    if (devices_[i].replaces_body_drag) body_left = std::min(body_left, 1.0 - f);
  }
  if (body_) {
    ForceSum b;
    body_->apply(in, b, diag);
    sum.drag += body_left * b.drag;
  }
  if (cd_area > 0.0) sum.force -= (0.5 * in.air.density * in.speed_rel * cd_area) * in.v_rel;
}

}  // namespace traj

namespace traj {

std::vector<EventDef> recovery_events(const std::vector<RecoveryDevice>& devices) {
  std::vector<EventDef> out;
  // The triggers located inside the step (apogee, descending through an altitude): a deployment `delay` later.
  for (std::size_t i = 0; i < devices.size(); ++i) {
    const RecoveryDevice& d = devices[i];
    if (d.kind != DeployKind::apogee && d.kind != DeployKind::altitude) continue;
    EventDef e;
    e.name = "trigger:" + d.name;
    if (d.kind == DeployKind::apogee) {
      e.g = WithEvent{"apogee"};
    } else {
      e.g = StateLevel{1, d.altitude};  // the altitude, y
      e.direction = Crossing::falling;
    }
    e.action = DeployDevice{i, d.delay};
    e.listed = false;
    out.push_back(std::move(e));
  }
  for (std::size_t i = 0; i < devices.size(); ++i) {
    EventDef e;
    e.name = "deploy:" + devices[i].name;
    e.g = AtDeployment{i};
    e.list_missing = true;
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace traj
