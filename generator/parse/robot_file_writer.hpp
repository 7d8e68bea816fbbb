#pragma once
// The robot-file format written back: a RobotDescription (typically read from a URDF) as a YAML
// robot file in general joint frames that reads back to the same exact description, with a
// comment per joint naming what it came from. `dynreg convert` prints it, so a user can add
// rotors, friction or a declared base-parameter set and go on from the robot file.
#include "robot_description.hpp"

#include <string>

namespace dynreg::gen {

std::string robot_file_text(const RobotDescription& rd, const std::string& command);

}  // namespace dynreg::gen
