#pragma once
// Air properties against altitude: a constant atmosphere or the 1976 US
// Standard Atmosphere (ISA). Models never call this; the solver takes a
// snapshot per evaluation and hands it to them (JSBSim's Inputs pattern).

#include "traj/api.hpp"

namespace traj TRAJ_API {

struct AirState {
  double density = 1.225;           // kg/m^3
  double viscosity = 1.7894e-5;     // Pa*s, dynamic viscosity mu
  double temperature = 288.15;      // K
  double pressure = 101325.0;       // Pa
  double speed_of_sound = 340.293988026089;  // m/s, of dry air at 288.15 K (dry_speed_of_sound)
  double kinematic_viscosity() const { return viscosity / density; }  // m^2/s
};

enum class AtmosphereModel { constant, isa };

struct AtmosphereDef {
  AtmosphereModel model = AtmosphereModel::constant;
  AirState constant;                // used by AtmosphereModel::constant
  double site_altitude = 0.0;       // m, altitude of y = 0 above sea level (isa)
  double temperature_offset = 0.0;  // K, added to the ISA temperature (isa)

  // Air at altitude y (m above the ground y = 0).
  AirState at(double y) const;
};

// The 1976 US Standard Atmosphere at geometric altitude h above sea level (m),
// valid from -5 km to 86 km; outside that the nearest layer is extended
// (isothermal above 84.852 km geopotential). dT shifts the temperature (K).
// Dry air: the speed of sound is dry_speed_of_sound(T), as the standard defines it.
AirState isa1976(double h, double dT = 0.0);

// Sutherland's law for air: dynamic viscosity (Pa*s) at temperature T (K).
double sutherland_viscosity(double T);

// Speed of sound of dry air as an ideal gas, sqrt(gamma R T) with gamma = 1.4
// and R = 287.05287 J/(kg K) (the 1976 standard's): 340.294 m/s at 288.15 K.
double dry_speed_of_sound(double T);

// Saturation vapour pressure of water (Pa) over a plane water surface at T (K):
// Buck (1996), e_s = 611.21 exp((18.678 - t/234.5) t / (257.14 + t)), t in degC
// (Buck, J. Appl. Meteor. 20, 1527 (1981), as revised in 1996). Within 0.05 %
// of the IAPWS values from -40 to 50 degC; over water also below freezing.
double saturation_vapour_pressure(double T);

// Moist air at total pressure p (Pa), temperature T (K) and relative humidity
// phi (0..1, e = phi e_s(T) < p), as an ideal-gas mixture of dry air and water vapour:
//   density        rho = (p - e) / (R_d T) + e / (R_v T)   (Dalton's partial pressures)
//   speed of sound c = sqrt(gamma_m R_m T), R_m = R* / M_m, M_m = (1 - x) M_d + x M_v,
//                  gamma_m = ((1 - x) 7/2 + x 4) / ((1 - x) 5/2 + x 3), x = e / p
//                  (dry air diatomic, gamma 1.4; water vapour triatomic, gamma 4/3)
//   viscosity      Sutherland's law at T (the vapour's effect on mu is neglected)
// With phi = 0 it is exactly the dry air of the 1976 standard: p / (R_d T) and
// dry_speed_of_sound(T).
AirState moist_air(double p, double T, double phi);

}  // namespace traj
