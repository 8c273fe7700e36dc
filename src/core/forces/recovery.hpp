#pragma once
// The recovery devices' drag (definitions: include/traj/forces/recovery.hpp).
// Whether and when each device deployed is the flight's mode (mode.hpp,
// FlightMode::deployed_at): the event finder locates its trigger, the driver
// switches it on; before that it adds nothing. Private to the core.
#include <limits>
#include <optional>
#include <vector>

#include "event_def.hpp"
#include "forces/drag.hpp"
#include "forces/force.hpp"
#include "traj/forces/recovery.hpp"
#include "traj/result.hpp"

namespace traj {

class RecoveryForce {
 public:
  // body: the body's own drag when a device replaces it (ramped out as that device inflates).
  RecoveryForce(std::vector<RecoveryDevice> devices, std::optional<DragForce> body);
  void apply(const ForceInputs& in, ForceSum& sum, Diagnostics* diag) const;
  using Lane = ByLane<RecoveryForce>;  // in SIMD lanes: lane by lane
  // The body's own drag's (DragForce::row_fraction); 1 without it.
  bool has_rows() const { return body_ && body_->has_rows(); }
  double row_fraction(const ForceInputs& a, const ForceInputs& b) const {
    return body_ ? body_->row_fraction(a, b) : 1.0;
  }

  const std::vector<RecoveryDevice>& devices() const { return devices_; }

 private:
  // 0 before deployment at t0, rising linearly to 1 over the inflation time.
  double opened(std::size_t i, double t0, double t, bool left) const;
  std::vector<RecoveryDevice> devices_;
  std::optional<DragForce> body_;
};

// The devices' events (event_def.hpp): each trigger located inside the
// step (apogee, descending through its altitude) deploys its device `delay`
// later (a mode change); "deploy:NAME" when each deploys (a time or the
// ejection: from the start).
std::vector<EventDef> recovery_events(const std::vector<RecoveryDevice>& devices);

}  // namespace traj
