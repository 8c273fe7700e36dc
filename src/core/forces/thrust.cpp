#include "forces/thrust.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>

#include "events.hpp"
#include "force_model.hpp"

namespace traj {

namespace {

// m/s, the air-relative speed along the launch direction from which a
// stable rocket points into the relative wind (docs/physics.md "Rocket
// attitude"); below it its attitude turns from the launch direction toward
// the relative wind by smootherstep(that speed / this), 6s^5 - 15s^4 + 10s^3:
// twice continuously differentiable at both ends, so the integrator meets no
// kink there.
constexpr double kWeathercockSpeed = 15.0;
constexpr double kLiftoffTol = 1e-13;  // s, liftoff time tolerance
constexpr int kLiftoffScan = 16;       // sign checks per curve segment when looking for liftoff

std::size_t segment_of(const std::vector<double>& time, double t) {
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  return static_cast<std::size_t>(it - time.begin()) - 1;
}

}  // namespace

double ThrustCurve::at(double t, bool left) const {
  if (t < 0.0 || t > time.back() || (t == time.back() && !left)) return 0.0;
  const std::size_t i = segment_of(time, t);
  if (i + 1 >= time.size()) return thrust.back();
  const double w = (t - time[i]) / (time[i + 1] - time[i]);
  return thrust[i] + w * (thrust[i + 1] - thrust[i]);
}

double ThrustCurve::impulse_at(double t) const {
  if (t <= 0.0) return 0.0;
  if (t >= time.back()) return impulse.back();
  const std::size_t i = segment_of(time, t);
  return impulse[i] + 0.5 * (thrust[i] + at(t)) * (t - time[i]);
}

ThrustCurve make_thrust_curve(std::vector<double> times, std::vector<double> thrust, double propellant_mass) {
  ThrustCurve c;
  if (times.empty() || times.front() > 0.0) {
    c.time.push_back(0.0);
    c.thrust.push_back(0.0);
  }
  c.time.insert(c.time.end(), times.begin(), times.end());
  c.thrust.insert(c.thrust.end(), thrust.begin(), thrust.end());
  c.impulse.assign(c.time.size(), 0.0);
  for (std::size_t i = 1; i < c.time.size(); ++i) {
    c.impulse[i] = c.impulse[i - 1] + 0.5 * (c.thrust[i - 1] + c.thrust[i]) * (c.time[i] - c.time[i - 1]);
  }
  c.propellant_mass = propellant_mass;
  return c;
}

double burn_time(const Motor& m) {
  return std::visit(Overloaded{[](const ConstantBurn& cb) { return cb.burn_time; },
                               [](const ThrustCurve& c) { return c.burn_time(); }},
                    m);
}

double total_impulse(const Motor& m) {
  return std::visit(Overloaded{[](const ConstantBurn& cb) { return cb.thrust() * cb.burn_time; },
                               [](const ThrustCurve& c) { return c.total_impulse(); }},
                    m);
}

std::vector<StageClock> stage_clock(const RocketDef& r) {
  std::vector<StageClock> out;
  out.reserve(r.stages.size());
  double t = 0.0;  // the previous stage's burnout
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    StageClock k;
    k.ignition = i == 0 ? 0.0 : t + r.stages[i].ignition_delay;
    k.burnout = k.ignition + burn_time(r.stages[i].motor);
    t = k.burnout;
    out.push_back(k);
  }
  return out;
}

double last_burnout_time(const RocketDef& r) { return stage_clock(r).back().burnout; }

double total_impulse(const RocketDef& r) {
  double sum = 0.0;
  for (const StageDef& s : r.stages) sum += total_impulse(s.motor);
  return sum;
}

double total_propellant(const RocketDef& r) {
  double sum = 0.0;
  for (const StageDef& s : r.stages) sum += s.propellant_mass;
  return sum;
}

double burnout_mass(const RocketDef& r, double m0) {
  double m = m0;
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    m -= r.stages[i].propellant_mass;
    if (i + 1 < r.stages.size()) m -= r.stages[i].dropped_mass;
  }
  return m;
}

double propellant_burned(const StageDef& s, double t) {
  return std::visit(Overloaded{[t](const ConstantBurn& cb) { return cb.burn_rate * std::clamp(t, 0.0, cb.burn_time); },
                               [&s, t](const ThrustCurve& c) {
                                 return s.propellant_mass * (c.impulse_at(t) / c.total_impulse());
                               }},
                    s.motor);
}

double liftoff_time(const StageDef& first, double m0, double gravity, const Vec3& direction) {
  const double w_dir = gravity * direction.y();  // weight component per kg along the launch direction
  if (const auto* cb = std::get_if<ConstantBurn>(&first.motor)) {
    const double excess0 = cb->thrust() - m0 * w_dir;
    if (excess0 > 0.0) return 0.0;
    // thrust > (m0 - m' t) g d_y once t > (m0 - T / (g d_y)) / m'
    const double t = (m0 - cb->thrust() / w_dir) / cb->burn_rate;
    return t < cb->burn_time ? t : kNever;
  }
  const ThrustCurve* curve = std::get_if<ThrustCurve>(&first.motor);  // the only other motor
  if (!curve) return kNever;
  const ThrustCurve& c = *curve;
  const double tb = c.burn_time();
  auto excess = [&](double t) { return c.at(t, t == tb) - (m0 - propellant_burned(first, t)) * w_dir; };
  double ga = excess(0.0);
  if (ga > 0.0) return 0.0;
  for (std::size_t i = 0; i + 1 < c.time.size(); ++i) {
    const double t0 = c.time[i], t1 = c.time[i + 1];
    for (int k = 1; k <= kLiftoffScan; ++k) {
      const double a = t0 + (t1 - t0) * (k - 1) / kLiftoffScan;
      const double b = k == kLiftoffScan ? t1 : t0 + (t1 - t0) * k / kLiftoffScan;
      const double gb = excess(b);
      if (gb > 0.0) return brent_root(excess, a, b, ga, gb, kLiftoffTol);
      ga = gb;
    }
  }
  return kNever;
}

ThrustForce::ThrustForce(RocketDef def, const Vec3& origin, const Vec3& direction)
    : def_(std::move(def)), origin_(origin), direction_(direction), clock_(stage_clock(def_)) {}

Vec3 ThrustForce::attitude(const ForceInputs& in) const {
  // On the pad and the rail: the launch direction.
  if (def_.rail_length > 0.0 && in.t < in.mode->left_rail && (in.r - origin_).dot(direction_) < def_.rail_length)
    return direction_;
  // Off it: into the relative wind, once the air flows from ahead (a rocket still, or falling back before
  // its thrust builds up, points the way it was launched).
  const double along = in.v_rel.dot(direction_);
  if (!(along > 0.0)) return direction_;
  const Vec3 wind_dir = in.v_rel / in.speed_rel;
  const double s = along / kWeathercockSpeed;
  if (s >= 1.0) return wind_dir;
  const Vec3 a = direction_ + (s * s * s * (10.0 + s * (6.0 * s - 15.0))) * (wind_dir - direction_);
  return a / a.norm();
}

void ThrustForce::apply(const ForceInputs& in, ForceSum& sum, Diagnostics* diag) const {
  double thrust = 0.0, mass_rate = 0.0;
  // The burning stage: ignition <= t < burnout, or at a breakpoint's left limit ignition < t <= burnout.
  for (std::size_t i = 0; i < clock_.size(); ++i) {
    const StageClock& k = clock_[i];
    const bool burning = in.left ? k.ignition < in.t && in.t <= k.burnout : k.ignition <= in.t && in.t < k.burnout;
    if (!burning) continue;
    const StageDef& s = def_.stages[i];
    std::visit(Overloaded{[&](const ConstantBurn& cb) {
                            thrust = cb.thrust();
                            mass_rate = -cb.burn_rate;
                          },
                          [&](const ThrustCurve& c) {
                            // On the stage's own clock; its burnout exactly (t - ignition may round off it).
                            const double local = in.t == k.burnout ? c.burn_time() : in.t - k.ignition;
                            thrust = c.at(local, in.left);
                            mass_rate = -s.propellant_mass * thrust / c.total_impulse();
                          }},
               s.motor);
    break;
  }
  if (diag) diag->thrust = thrust;
  if (thrust == 0.0) return;
  sum.force += thrust * attitude(in);
  sum.mass_rate += mass_rate;
}

void LaunchGuide::constrain(double t, const Vec3& r, double left_rail, Vec3& accel, Vec3& vel_rate) const {
  if (t < liftoff) {  // on the pad: the pad carries the weight
    accel.setZero();
    vel_rate.setZero();
    return;
  }
  if (rail_length > 0.0 && t < left_rail && on_rail(r)) accel = direction * accel.dot(direction);
}

void add_rocket(const Problem& p, std::vector<ForceModel>& forces, std::vector<double>& breakpoints,
                std::optional<LaunchGuide>& guide) {
  const RocketDef& r = *p.rocket;
  const Vec3 d = p.launch.direction;
  forces.emplace_back(ThrustForce(r, p.launch.position, d));
  const std::vector<StageClock> clock = stage_clock(r);
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    const StageClock& k = clock[i];
    if (i > 0 && k.ignition > clock[i - 1].burnout) breakpoints.push_back(k.ignition);
    if (const auto* c = std::get_if<ThrustCurve>(&r.stages[i].motor)) {
      for (std::size_t j = 1; j + 1 < c->time.size(); ++j) breakpoints.push_back(k.ignition + c->time[j]);
    }
    breakpoints.push_back(k.burnout);
  }
  LaunchGuide g;
  g.origin = p.launch.position;
  g.direction = d;
  g.rail_length = r.rail_length;
  // Only a rocket at rest sits on the pad; one launched with a speed is already flying.
  const bool on_pad = r.wait_for_liftoff && p.launch.velocity.isZero();
  g.liftoff = on_pad ? liftoff_time(r.stages.front(), p.body.mass, p.gravity, d) : 0.0;
  if (g.liftoff > 0.0 && g.liftoff < kNever) breakpoints.push_back(g.liftoff);
  if (g.rail_length > 0.0 || g.liftoff > 0.0) guide = g;
}

}  // namespace traj

namespace traj {

namespace {

std::string stage_event(std::string_view what, std::size_t i) { return std::string(what) + ":" + std::to_string(i + 1); }

}  // namespace

RocketSummary rocket_summary(const RocketDef& def, const LaunchGuide* guide, const StateVec& x0) {
  RocketSummary r;
  r.total_impulse = total_impulse(def);
  r.propellant_mass = total_propellant(def);
  r.stages.resize(def.stages.size());
  r.stages[0].ignition = EventPoint{0.0, x0};
  const double held = guide ? guide->liftoff : 0.0;
  if (held < kNever) r.liftoff_time = held;
  return r;
}

std::vector<EventDef> rocket_events(const RocketDef& def, const LaunchGuide* guide, double ejection) {
  std::vector<EventDef> out;
  const double held = guide ? guide->liftoff : 0.0;  // s, on the pad before this (kNever: it never lifts off)
  if (guide && guide->rail_length > 0.0) {
    EventDef e;
    e.name = "rail_exit";
    const LaunchGuide g = *guide;
    e.g = StateFunction{[g](const StateVec& x) { return (position(x) - g.origin).dot(g.direction) - g.rail_length; }};
    e.direction = Crossing::rising;
    e.action = LeaveRail{};
    e.record = [](Summary& s, const Occurrence& o) { s.rocket->rail_exit = EventPoint{o.t, o.x}; };
    out.push_back(std::move(e));
  }
  EventDef liftoff;
  liftoff.name = "liftoff";
  liftoff.g = AtTime{held};  // 0: at the launch
  out.push_back(std::move(liftoff));
  // Each stage's burnout and the next one's ignition, where the spent stage drops off: breakpoints.
  // One stage: "burnout"; several: burnout:N, separation:N (stage N drops off), ignition:N.
  const std::vector<StageClock> clock = stage_clock(def);
  const std::size_t n = clock.size();
  for (std::size_t i = 0; i < n; ++i) {
    EventDef burnout;
    burnout.name = n == 1 ? std::string("burnout") : stage_event("burnout", i);
    burnout.g = AtTime{clock[i].burnout};
    if (i == 0 && held == kNever) burnout.terminal = Status::no_liftoff;  // it burnt out on the pad
    const bool last = i + 1 == n;
    burnout.record = [i, last](Summary& s, const Occurrence& o) {
      s.rocket->stages[i].burnout = EventPoint{o.t, o.x};
      if (last) s.rocket->burnout = s.rocket->stages[i].burnout;
    };
    out.push_back(std::move(burnout));
    if (last) break;
    EventDef sep;
    sep.name = stage_event("separation", i);
    sep.g = AtTime{clock[i + 1].ignition};
    sep.action = DropMass{def.stages[i].dropped_mass};  // the state jumps: the step is cut here
    sep.record = [i](Summary& s, const Occurrence& o) { s.rocket->stages[i].separation = EventPoint{o.t, o.x}; };
    out.push_back(std::move(sep));
    EventDef ignition;
    ignition.name = stage_event("ignition", i + 1);
    ignition.g = AtTime{clock[i + 1].ignition};
    ignition.list_missing = true;
    ignition.record = [i](Summary& s, const Occurrence& o) { s.rocket->stages[i + 1].ignition = EventPoint{o.t, o.x}; };
    out.push_back(std::move(ignition));
  }
  if (ejection < kNever) {
    EventDef e;
    e.name = "ejection";
    e.g = AtTime{ejection};
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace traj
