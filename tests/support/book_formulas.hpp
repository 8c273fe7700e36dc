#pragma once
// The book's formulas exactly as printed (Bourg, Physics for Game Developers,
// "Projectiles", Tables 6-1 to 6-4), one namespace per table. phi in radians.
// The test oracle for traj::VacuumFlight, which generalises them to any
// launch and target heights and any azimuth; nothing outside the tests uses them.
#include <cmath>

namespace traj::book {

namespace table_6_1 {  // target and launch point at the same level
inline double x(double v0, double phi, double t) { return (v0 * std::cos(phi)) * t; }
inline double y(double v0, double phi, double g, double t) { return (v0 * std::sin(phi)) * t - (g * t * t) / 2; }
inline double vx(double v0, double phi) { return v0 * std::cos(phi); }
inline double vy(double v0, double phi, double g, double t) { return v0 * std::sin(phi) - g * t; }
inline double v(double v0, double phi, double g, double t) {
  return std::sqrt(v0 * v0 - 2 * g * t * v0 * std::sin(phi) + g * g * t * t);
}
inline double h(double v0, double phi, double g) { return (v0 * v0 * std::sin(phi) * std::sin(phi)) / (2 * g); }
inline double R(double v0, double phi, double T) { return v0 * T * std::cos(phi); }
inline double T(double v0, double phi, double g) { return (2 * v0 * std::sin(phi)) / g; }
}  // namespace table_6_1

namespace table_6_2 {  // target higher by b
inline double h(double v0, double phi, double g) { return table_6_1::h(v0, phi, g); }
inline double T(double v0, double phi, double g, double b) {
  return (v0 * std::sin(phi)) / g + std::sqrt((2 * (h(v0, phi, g) - b)) / g);
}
}  // namespace table_6_2

namespace table_6_3 {  // target lower by b
inline double h(double v0, double phi, double g, double b) { return b + table_6_1::h(v0, phi, g); }
inline double T(double v0, double phi, double g, double b) {
  return (v0 * std::sin(phi)) / g + std::sqrt((2 * h(v0, phi, g, b)) / g);
}
}  // namespace table_6_3

namespace table_6_4 {  // dropped at speed v0 from height h
inline double x(double v0, double t) { return v0 * t; }
inline double y(double h, double g, double t) { return h - (g * t * t) / 2; }
inline double vx(double v0) { return v0; }
inline double vy(double g, double t) { return -g * t; }
inline double v(double v0, double g, double t) { return std::sqrt(v0 * v0 + g * g * t * t); }
inline double h(double g, double t) { return (g * t * t) / 2; }
inline double R(double v0, double T) { return v0 * T; }
inline double T(double h, double g) { return std::sqrt((2 * h) / g); }
}  // namespace table_6_4

}  // namespace traj::book
