#include "control/smart3_model.hpp"

#include "smart3/smart3.h"

namespace dynreg::control {
const RobotModel& smart3_model() {
  static const RobotModel model = DYNREG_ROBOT_MODEL(smart3);
  return model;
}
}  // namespace dynreg::control
