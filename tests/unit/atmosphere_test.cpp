// The 1976 US Standard Atmosphere against its published table values, and
// moist air (saturation vapour pressure, density, speed of sound) against
// the published reference formulations.
#include <gtest/gtest.h>

#include <cmath>

#include "traj/atmosphere.hpp"

namespace traj {
namespace {

constexpr double kRelTable = 2e-4;  // the standard's tables print 5 significant digits

TEST(AtmosphereTest, Isa1976TableValues) {
  struct Row {
    double h, T, p, rho;
  };
  // Geometric altitude (m), temperature (K), pressure (Pa), density (kg/m^3): US 1976 tables.
  const Row rows[] = {{0, 288.15, 101325, 1.2250},      {1000, 281.65, 89876, 1.1117},
                      {5000, 255.68, 54048, 0.73643},   {11000, 216.77, 22700, 0.36480},
                      {20000, 216.65, 5529.3, 0.088910}, {32000, 228.49, 889.06, 0.013555}};
  for (const Row& r : rows) {
    const AirState a = isa1976(r.h);
    EXPECT_NEAR(a.temperature, r.T, kRelTable * r.T) << r.h;
    EXPECT_NEAR(a.pressure, r.p, kRelTable * r.p) << r.h;
    EXPECT_NEAR(a.density, r.rho, kRelTable * r.rho) << r.h;
  }
}

TEST(AtmosphereTest, SpeedOfSoundIsa1976TableValues) {
  constexpr double kTableAbs = 0.01;  // m/s: the standard's tables print 340.29, 295.07, ...
  struct Row {
    double h, c;
  };
  // Geometric altitude (m), speed of sound (m/s): US 1976 tables (sqrt(1.4 R T), dry air).
  const Row rows[] = {{-5000, 358.99}, {0, 340.29}, {1000, 336.43}, {11000, 295.15}, {20000, 295.07}, {32000, 303.02}};
  for (const Row& r : rows) EXPECT_NEAR(isa1976(r.h).speed_of_sound, r.c, kTableAbs) << r.h;
  EXPECT_NEAR(isa1976(0).speed_of_sound, 340.294, 5e-4);  // sea level, to the table's 6 digits
  // At the tropopause, 11 km geopotential (11019 m geometric): 216.65 K, 295.070 m/s (to the printed digit).
  const double r0 = 6356766.0, H = 11000.0;
  EXPECT_NEAR(isa1976(r0 * H / (r0 - H)).speed_of_sound, 295.070, 1e-3);
  EXPECT_EQ(isa1976(0).speed_of_sound, dry_speed_of_sound(288.15));
  EXPECT_EQ(AirState{}.speed_of_sound, dry_speed_of_sound(288.15));  // the default air is the ISA's sea level
}

TEST(AtmosphereTest, SaturationVapourPressureAgainstIapws) {
  // Buck's formula claims 0.05 % over -40..50 degC; the steam tables print 4-5 digits.
  constexpr double kRel = 1e-3;
  struct Row {
    double t_c, p;  // degC, Pa: saturation pressure of water (IAPWS, as in the steam tables)
  };
  const Row rows[] = {{0.01, 611.657}, {10, 1228.2}, {20, 2339.3}, {30, 4246.9}, {40, 7384.9}, {50, 12352}};
  for (const Row& r : rows) EXPECT_NEAR(saturation_vapour_pressure(r.t_c + 273.15), r.p, kRel * r.p) << r.t_c;
}

// CIPM-2007 (Picard, Davis, Glaeser, Fujii, Metrologia 45, 149 (2008)), the
// metrological formula for moist air, from its published coefficients: an
// independent reference for moist_air's ideal-gas mixture.
double cipm2007_density(double p, double t_c, double h) {
  const double T = t_c + 273.15;
  const double psv = std::exp(1.2378847e-5 * T * T - 1.9121316e-2 * T + 33.93711047 - 6.3431645e3 / T);
  const double f = 1.00062 + 3.14e-8 * p + 5.6e-7 * t_c * t_c;  // enhancement factor
  const double xv = h * f * psv / p;
  const double Z = 1.0 -
                   p / T *
                       (1.58123e-6 - 2.9331e-8 * t_c + 1.1043e-10 * t_c * t_c + (5.707e-6 - 2.051e-8 * t_c) * xv +
                        (1.9898e-4 - 2.376e-6 * t_c) * xv * xv) +
                   p * p / (T * T) * (1.83e-11 - 0.765e-8 * xv * xv);
  const double Ma = 28.96546e-3, Mv = 18.01528e-3, R = 8.314472;  // x_CO2 = 0.0004
  return p * Ma / (Z * R * T) * (1.0 - xv * (1.0 - Mv / Ma));
}

TEST(AtmosphereTest, MoistAirDensityAgreesWithCipm2007) {
  // The ideal-gas mixture leaves out the compressibility (Z = 0.9996 near sea
  // level) and the enhancement factor (f = 1.004): 6e-4 at most over this grid.
  constexpr double kRel = 1e-3;
  for (double p : {80000.0, 101325.0, 105000.0})
    for (double t : {0.0, 10.0, 20.0, 30.0, 40.0})
      for (double h : {0.0, 0.5, 1.0}) {
        const double ref = cipm2007_density(p, t, h);
        EXPECT_NEAR(moist_air(p, t + 273.15, h).density, ref, kRel * ref) << p << " Pa " << t << " degC " << h;
      }
  // Humid air is lighter: 20 degC, 1013.25 hPa, 50 %: 1.1993 kg/m^3 (CIPM-2007) against 1.2041 dry.
  EXPECT_LT(moist_air(101325, 293.15, 0.5).density, moist_air(101325, 293.15, 0.0).density - 0.004);
  // Dry air at the ISA sea level is the 1976 table's 1.2250 kg/m^3 and 340.294 m/s.
  EXPECT_NEAR(moist_air(101325, 288.15, 0.0).density, 1.2250, 1e-4);
  EXPECT_EQ(moist_air(101325, 288.15, 0.0).speed_of_sound, dry_speed_of_sound(288.15));
}

// Cramer (J. Acoust. Soc. Am. 93, 2510 (1993)), eq. on p. 2514 with its
// published coefficients (x_CO2 = 0.0004, saturation pressure and enhancement
// factor as in CIPM), valid 0..30 degC and 75..102 kPa.
double cramer1993_speed(double t, double p, double h) {
  const double T = t + 273.15;
  const double psv = std::exp(1.2378847e-5 * T * T - 1.9121316e-2 * T + 33.93711047 - 6.3431645e3 / T);
  const double xw = h * (1.00062 + 3.14e-8 * p + 5.6e-7 * t * t) * psv / p, xc = 0.0004;
  return 331.5024 + 0.603055 * t - 0.000528 * t * t + (51.471935 + 0.1495874 * t - 0.000782 * t * t) * xw +
         (-1.82e-7 + 3.73e-8 * t - 2.93e-10 * t * t) * p + (-85.20931 - 0.228525 * t + 5.91e-5 * t * t) * xc -
         2.835149 * xw * xw - 2.15e-13 * p * p + 29.179762 * xc * xc + 0.000486 * xw * p * xc;
}

TEST(AtmosphereTest, MoistAirSpeedOfSoundAgreesWithCramer1993) {
  constexpr double kRel = 1e-3;        // the ideal gas (gamma 1.4) runs 0.04 % below Cramer's real air
  constexpr double kRiseRel = 0.05;    // the rise with humidity (0.2..2.4 m/s here) to within 5 %
  for (double p : {75000.0, 101325.0})
    for (double t : {0.0, 10.0, 20.0, 30.0}) {
      const double dry = moist_air(p, t + 273.15, 0.0).speed_of_sound;
      EXPECT_NEAR(dry, cramer1993_speed(t, p, 0.0), kRel * dry) << p << " " << t;
      for (double h : {0.5, 1.0}) {
        const double c = moist_air(p, t + 273.15, h).speed_of_sound;
        const double ref = cramer1993_speed(t, p, h);
        EXPECT_NEAR(c, ref, kRel * ref) << p << " " << t << " " << h;
        const double rise = ref - cramer1993_speed(t, p, 0.0);
        EXPECT_NEAR(c - dry, rise, kRiseRel * rise) << p << " " << t << " " << h;
      }
    }
}

TEST(AtmosphereTest, SutherlandViscosityAtSeaLevel) {
  EXPECT_NEAR(sutherland_viscosity(288.15), 1.7894e-5, 1e-9);
  EXPECT_NEAR(isa1976(0).viscosity, 1.7894e-5, 1e-9);
}

TEST(AtmosphereTest, SiteAltitudeShiftsTheProfile) {
  AtmosphereDef a;
  a.model = AtmosphereModel::isa;
  a.site_altitude = 1500;
  EXPECT_NEAR(a.at(500).density, isa1976(2000).density, 1e-12);
  EXPECT_EQ(AtmosphereDef{}.at(12345).density, 1.225);  // constant model ignores altitude
}

TEST(AtmosphereTest, FiniteFarOutsideTheStandard) {
  for (double h : {-5000.0, 86000.0, 150000.0, 1e6}) {
    const AirState a = isa1976(h);
    EXPECT_TRUE(std::isfinite(a.density) && a.density > 0) << h;
    EXPECT_TRUE(std::isfinite(a.viscosity) && a.viscosity > 0) << h;
  }
}

}  // namespace
}  // namespace traj
