#include "traj/atmosphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace traj {

namespace {

constexpr double kEarthRadius = 6356766.0;  // m, US 1976 effective radius
constexpr double kG0 = 9.80665;             // m/s^2
constexpr double kR = 287.05287;            // J/(kg K), specific gas constant for air (R*/M0)
constexpr double kGamma = 1.4;              // ratio of specific heats of dry air
constexpr double kRv = 8.31432 / 0.01801528;  // J/(kg K), water vapour: R* / M_v (461.5)

struct Layer {
  double base;   // m, geopotential altitude of the layer floor
  double lapse;  // K/m
};
// Geopotential layer floors and lapse rates of the 1976 standard.
constexpr std::array<Layer, 7> kLayers{{{0.0, -0.0065},
                                        {11000.0, 0.0},
                                        {20000.0, 0.001},
                                        {32000.0, 0.0028},
                                        {47000.0, 0.0},
                                        {51000.0, -0.0028},
                                        {71000.0, -0.002}}};

}  // namespace

double sutherland_viscosity(double T) { return 1.458e-6 * T * std::sqrt(T) / (T + 110.4); }

double dry_speed_of_sound(double T) { return std::sqrt(kGamma * kR * T); }

double saturation_vapour_pressure(double T) {
  const double t = T - 273.15;
  return 611.21 * std::exp((18.678 - t / 234.5) * (t / (257.14 + t)));
}

AirState moist_air(double p, double T, double phi) {
  const double e = phi * saturation_vapour_pressure(T);  // Pa, partial pressure of the vapour
  const double x = e / p;                                 // mole fraction of the vapour
  AirState a;
  a.pressure = p;
  a.temperature = T;
  a.density = (p - e) / (kR * T) + e / (kRv * T);
  // Molar heat capacities in units of R*: 7/2 and 5/2 (dry air), 4 and 3 (vapour).
  const double gamma = ((1.0 - x) * 3.5 + x * 4.0) / ((1.0 - x) * 2.5 + x * 3.0);
  // R_m = R* / M_m = 1 / ((1 - x) / R_d + x / R_v) (mole-fraction weighted molar mass).
  const double r_mix = 1.0 / ((1.0 - x) / kR + x / kRv);
  a.speed_of_sound = std::sqrt(gamma * r_mix * T);
  a.viscosity = sutherland_viscosity(T);
  return a;
}

AirState isa1976(double h, double dT) {
  const double H = kEarthRadius * h / (kEarthRadius + h);  // geopotential altitude
  double T = 288.15;
  double p = 101325.0;
  // Walk up the layers, carrying base temperature and pressure.
  for (std::size_t i = 0; i < kLayers.size(); ++i) {
    const Layer& L = kLayers[i];
    const double top = (i + 1 < kLayers.size()) ? kLayers[i + 1].base : 84852.0;
    const double dh = std::min(H, top) - L.base;
    if (L.lapse == 0.0) {
      p *= std::exp(-kG0 * dh / (kR * T));
    } else {
      const double T1 = T + L.lapse * dh;
      p *= std::pow(T1 / T, -kG0 / (kR * L.lapse));
      T = T1;
    }
    if (H <= top) break;
  }
  // Above 84.852 km (the standard's last geopotential level) hold T and let
  // pressure fall isothermally, instead of running the last lapse rate on.
  constexpr double kTop = 84852.0;
  if (H > kTop) p *= std::exp(-kG0 * (H - kTop) / (kR * T));
  AirState a;
  a.temperature = T + dT;
  a.pressure = p;
  a.density = p / (kR * a.temperature);
  a.viscosity = sutherland_viscosity(a.temperature);
  a.speed_of_sound = dry_speed_of_sound(a.temperature);
  return a;
}

AirState AtmosphereDef::at(double y) const {
  if (model == AtmosphereModel::constant) return constant;
  return isa1976(site_altitude + y, temperature_offset);
}

}  // namespace traj
