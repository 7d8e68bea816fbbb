#pragma once
// The generated COMAU SMART-3 (first three joints) model of generated/smart3/, as a RobotModel.
#include "robot_model.hpp"

namespace dynreg::control {
const RobotModel& smart3_model();
}
