#pragma once
// The running extremes of a run: the largest speed, Mach number and
// acceleration, taken at the ends of the accepted steps and at the run's
// end. Private to the core (the flight observer runs it).
#include <algorithm>
#include <optional>

#include "force_model.hpp"
#include "traj/problem.hpp"
#include "traj/result.hpp"
#include "traj/vec.hpp"

namespace traj {

class Extremes {
 public:
  Extremes(const Problem& p, const System& sys, const StateVec& x0) : sys_(sys) {
    max_speed_ = velocity(x0).norm();
    if (p.drag) max_mach_ = sys.mach(x0);
  }

  // The end of an accepted step: x1 and f1 = dx/dt there (the left limit at a
  // breakpoint, burnout: the acceleration just before it).
  void step_end(const StateVec& x1, const StateVec& f1) {
    max_speed_ = std::max(max_speed_, velocity(x1).norm());
    if (max_mach_) max_mach_ = std::max(*max_mach_, sys_.mach(x1));
    max_acceleration_ = std::max(max_acceleration_, f1.segment<3>(3).norm());  // dx/dt's velocity part: the acceleration
  }

  // The run's end at x: counts too; then the summary's fields.
  void finish(const StateVec& x, Summary& s) {
    max_speed_ = std::max(max_speed_, velocity(x).norm());
    if (max_mach_) max_mach_ = std::max(*max_mach_, sys_.mach(x));
    s.max_speed = max_speed_;
    s.max_mach = max_mach_;
    s.max_acceleration = max_acceleration_;
  }

 private:
  const System& sys_;
  double max_speed_ = 0.0;
  std::optional<double> max_mach_;
  double max_acceleration_ = 0.0;
};

}  // namespace traj
