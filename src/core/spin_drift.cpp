#include "traj/spin_drift.hpp"

#include <cmath>

namespace traj {

namespace {

constexpr double kInch = 0.0254;                   // m
constexpr double kGrain = 0.45359237 / 7000.0;     // kg
constexpr double kMillerSpeed = 2800.0 * 0.3048;   // m/s, Miller's reference 2800 ft/s

}  // namespace

double miller_stability_factor(double mass, double diameter, double length, double twist, double speed,
                               double density) {
  const double m = mass / kGrain;
  const double d = diameter / kInch;
  const double t = twist / diameter;   // calibers per turn
  const double l = length / diameter;  // calibers
  const double sg = 30.0 * m / (t * t * d * d * d * l * (1.0 + l * l));
  const double fv = std::cbrt(speed / kMillerSpeed);
  const double fa = kMillerReferenceDensity / density;
  return sg * fv * fa;
}

double litz_spin_drift(double sg, double time) { return 1.25 * (sg + 1.2) * std::pow(time, 1.83) * kInch; }

std::optional<double> stability_factor(const Problem& p) {
  if (!p.twist || !p.drag) return std::nullopt;
  const double rho = p.atmosphere.at(p.launch.position.y()).density;
  return miller_stability_factor(p.body.mass, p.body.diameter, p.body.length, p.twist->length,
                                 p.launch.velocity.norm(), rho);
}

std::optional<double> spin_drift_at(const Problem& p, double time) {
  const std::optional<double> sg = stability_factor(p);
  if (!sg) return std::nullopt;
  const double sd = litz_spin_drift(*sg, time);
  return p.twist->right_hand ? sd : -sd;
}

}  // namespace traj
