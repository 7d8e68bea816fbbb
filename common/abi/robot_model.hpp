#pragma once
// A generated robot, seen by the runtime, identification, the loader and the Python package
// through its C ABI: RobotModel is the struct dynreg_robot_model that every generated robot fills
// (<robot>_robot_model() in generated/<robot>/<robot>.cpp), printed from the generator's ABI
// table (generator/abi_table/abi_table.cpp) into dynreg_robot_model.h. Every array is row-major; n = dof,
// p = number of base parameters pi, N = number of standard parameters theta. A function the
// robot does not have (the task-space functions where n is not 3 or 6) is a null pointer, and its
// entry in `functions` says why. Nothing here includes GiNaC or names a particular robot.
#include "dynreg_robot_model.h"

namespace dynreg {

using RobotModel = ::dynreg_robot_model;

}  // namespace dynreg

// The RobotModel of a generated robot linked into the program, e.g. DYNREG_ROBOT_MODEL(smart3)
// after #include "smart3/smart3.h": a copy of what smart3_robot_model() points to.
#define DYNREG_ROBOT_MODEL(r) (*r##_robot_model())
