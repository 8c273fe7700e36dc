#pragma once
// Rocket motor files: RASP .eng (the ThrustCurve.org / OpenRocket text
// format) and RockSim .rse (XML). Errors are InputError "file:line: message".
//
// .eng: ';' starts a comment (whole line or rest of line); the first other
// line is the header "name diameter_mm length_mm delays propellant_kg
// total_kg manufacturer" (delays may be "P", "0", "3-5-7"; the manufacturer
// may contain spaces); then one "time_s thrust_N" pair per line, times
// strictly increasing, thrust >= 0. The (0, 0) point is implicit when the
// first time is > 0. One motor per file.
// .rse: the first <engine> element (code, dia and len in mm, delays, propWt
// and initWt in grams, mfg) and its <eng-data t=".." f=".."/> points.
#include <string>
#include <string_view>

#include "traj/forces/thrust.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

struct MotorFile {
  std::string name;           // designation, e.g. "C6"
  std::string manufacturer;
  std::string delays;         // as written
  double diameter = 0.0;      // m
  double length = 0.0;        // m
  double propellant_mass = 0.0;  // kg
  double total_mass = 0.0;       // kg, loaded motor (casing + propellant)
  ThrustCurve curve;             // with the implicit (0,0) point
  std::string source;            // file name, for messages
};

MotorFile parse_eng(std::string_view text, const std::string& name);
MotorFile parse_rse(std::string_view text, const std::string& name);
// By extension (.eng or .rse, case-insensitive); IoError when unreadable.
MotorFile load_motor(const std::string& path);

}  // namespace io
}  // namespace traj
