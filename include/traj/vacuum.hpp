#pragma once
// The book's closed forms (Tables 6-1 to 6-4), generalised to any launch and
// target heights and any azimuth. Gravity only, flat ground.
#include <string_view>

#include "traj/problem.hpp"
#include "traj/range_table.hpp"
#include "traj/result.hpp"
#include "traj/solve.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

// The four launch cases of the book.
enum class LaunchCase { same_level, target_higher, target_lower, dropped };
std::string_view to_string(LaunchCase c);
LaunchCase classify(const Problem& p);

class VacuumFlight {
 public:
  explicit VacuumFlight(const Problem& p);

  Vec3 position(double t) const;  // m
  Vec3 velocity(double t) const;  // m/s
  double speed(double t) const;   // m/s, the book's v(t)
  StateVec state(double t) const;

  // False when the target plane lies above the apex (or above a launch that
  // never rises): the flight then ends on the ground (y = 0) instead, as
  // the integrator's does (status ground).
  bool reaches_target() const { return reaches_; }
  // s, when the flight ends: on the target plane descending (the book's T),
  // or on the ground when reaches_target() is false.
  double end_time() const { return T_; }
  bool has_apex() const { return v0_.y() > 0.0; }  // it rises: vy turns from + to - at apex_time()
  double apex_time() const { return t_apex_; }     // s (0 when it never rises)
  double apex_height() const;                      // m, absolute altitude at apex_time()
  double range() const;                            // m, the book's R: horizontal distance at end_time()

  // Writes samples every `interval` s from launch, plus the exact final row,
  // and the rows of `grid` to `rows` (at t = distance / horizontal speed).
  Summary run(double interval, const SampleSink& sink, const DownrangeGrid& grid = {},
              const DownrangeSink& rows = {}) const;

 private:
  Vec3 r0_, v0_, down_;
  Sightline los_;  // the rows of a grid along the line of sight
  double g_, m_, end_y_, T_, t_apex_;
  bool reaches_ = true;
};

}  // namespace traj
