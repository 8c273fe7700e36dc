#include "traj/vacuum.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "sample_grid.hpp"

namespace traj {

std::string_view to_string(LaunchCase c) {
  switch (c) {
    case LaunchCase::same_level: return "same_level";
    case LaunchCase::target_higher: return "target_higher";
    case LaunchCase::target_lower: return "target_lower";
    case LaunchCase::dropped: return "dropped";
  }
  return "unknown";
}

LaunchCase classify(const Problem& p) {
  const double y0 = p.launch.position.y();
  const double yt = p.target.height;
  if (y0 == yt) return LaunchCase::same_level;
  if (yt > y0) return LaunchCase::target_higher;
  return p.launch.velocity.y() == 0.0 ? LaunchCase::dropped : LaunchCase::target_lower;
}

double impact_angle_deg(const Vec3& v) {
  const double horizontal = std::hypot(v.x(), v.z());
  return std::atan2(-v.y(), horizontal) * 180.0 / std::numbers::pi;
}

namespace {
// Descending root of y0 + vy0 t - g t^2/2 = y0 - drop, written to avoid cancellation (disc >= 0).
double descending_root(double vy0, double g, double drop, double disc) {
  const double sq = std::sqrt(disc);
  return vy0 >= 0.0 ? (vy0 + sq) / g : 2.0 * drop / (sq - vy0);
}
}  // namespace

VacuumFlight::VacuumFlight(const Problem& p)
    : r0_(p.launch.position), v0_(p.launch.velocity), down_(p.launch.downrange()), los_(sightline(p)), g_(p.gravity),
      m_(p.body.mass), end_y_(p.target.height) {
  const double vy0 = v0_.y();
  t_apex_ = vy0 > 0.0 ? vy0 / g_ : 0.0;
  const double drop = r0_.y() - p.target.height;  // how far the target lies below launch
  const double disc = vy0 * vy0 + 2.0 * g_ * drop;
  reaches_ = !(disc < 0.0 || (drop < 0.0 && vy0 <= 0.0));
  if (reaches_) {
    T_ = descending_root(vy0, g_, drop, disc);
  } else {  // the plane is above the apex: the flight ends on the ground (launch.height >= 0)
    end_y_ = 0.0;
    T_ = descending_root(vy0, g_, r0_.y(), vy0 * vy0 + 2.0 * g_ * r0_.y());
  }
}

Vec3 VacuumFlight::position(double t) const {
  Vec3 r = r0_ + v0_ * t;
  r.y() -= 0.5 * g_ * t * t;
  return r;
}

Vec3 VacuumFlight::velocity(double t) const {
  Vec3 v = v0_;
  v.y() -= g_ * t;
  return v;
}

double VacuumFlight::speed(double t) const { return velocity(t).norm(); }

StateVec VacuumFlight::state(double t) const { return make_state(position(t), velocity(t), m_); }

double VacuumFlight::apex_height() const { return position(t_apex_).y(); }

double VacuumFlight::range() const {
  const Vec3 d = position(T_) - r0_;
  return std::hypot(d.x(), d.z());
}

Summary VacuumFlight::run(double interval, const SampleSink& sink, const DownrangeGrid& grid,
                          const DownrangeSink& rows) const {
  // Downrange rows: the horizontal motion is uniform, so row k is at t = d_k / (v0 . downrange).
  // Along a line of sight a (from its origin o): c + b t - q t^2 = d_k, c = (r0 - o).a, b = v0.a,
  // q = g a_y / 2, whose first root is 2 (d_k - c) / (b + sqrt(b^2 - 4 q (d_k - c))).
  double t_end = T_;
  bool ended_downrange = false;
  const Vec3 o = grid.along_sight ? los_.origin : r0_;
  const Vec3 a = grid.along_sight ? los_.along : down_;
  const double c = grid.along_sight ? (r0_ - o).dot(a) : 0.0;
  const double along = v0_.dot(a);
  const double q = 0.5 * g_ * a.y();
  const auto row_time = [&](double d) {
    if (q == 0.0) return (d - c) / along;
    const double disc = along * along - 4.0 * q * (d - c);
    if (!(disc >= 0.0)) return std::numeric_limits<double>::infinity();  // the flight turns back first
    return 2.0 * (d - c) / (along + std::sqrt(disc));
  };
  if (rows && grid.every > 0.0 && along > 0.0) {
    const SampleGrid distances(grid.every);
    for (long k = 1;; ++k) {
      const double d = distances.time(k);
      if (!(d <= grid.to)) break;
      const double t = row_time(d);
      if (!(t >= 0.0 && t <= T_)) break;
      StateVec x = state(t);
      x.segment<3>(0) += (d - (position(t) - o).dot(a)) * a;  // exactly d along
      rows(d, Sample{t, x, {}, {}});
      if (!(distances.time(k + 1) <= grid.to) && std::isfinite(grid.to)) {
        t_end = t;
        ended_downrange = t < T_;
        break;
      }
    }
  }
  StateVec end = state(t_end);
  if (!ended_downrange) end[1] = end_y_;  // on the plane (or the ground) by definition, without rounding residue
  if (sink) {
    const long n = interval > 0.0 ? static_cast<long>(std::floor(t_end / interval)) : 0;
    const SampleGrid times(interval);
    for (long i = 0; i <= n; ++i) {
      const double t = times.time(i);
      if (i > 0 && t >= t_end) break;
      sink(Sample{t, state(t), {}, {}});
    }
    if (t_end > 0.0) sink(Sample{t_end, end, {}, ended_downrange ? "" : reaches_ ? "impact" : "ground"});
  }
  Summary s;
  s.status = ended_downrange ? Status::downrange : reaches_ ? Status::impact : Status::ground;
  s.solver = SolverKind::analytic;
  if (has_apex() && t_apex_ <= t_end) s.apex = EventPoint{t_apex_, state(t_apex_)};
  s.final_state = {t_end, end};
  if (s.status == Status::impact) {
    s.time_of_flight = T_;
    s.range = range();
    s.impact = s.final_state;
  }
  s.max_speed = std::max(v0_.norm(), speed(t_end));  // speed is convex in t: largest at an end
  return s;
}

}  // namespace traj
