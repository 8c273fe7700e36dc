#include "forces/standard_drag.hpp"

#include <numbers>

namespace traj {

StandardDragForce::StandardDragForce(const StandardDrag& def, double diameter)
    : cd_std_(def.cd), k_(std::numbers::pi / (8.0 * def.bc)), diameter_(diameter), form_factor_(def.form_factor) {}

}  // namespace traj
