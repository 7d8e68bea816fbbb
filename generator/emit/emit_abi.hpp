#pragma once
// Emit, robot-independent part: the texts printed from the ABI table (abi_table.hpp) for the
// code that uses any generated robot. `dynreg abi` writes them; the build and the tests compare.
#include <string>

namespace dynreg::gen {

// The C struct dynreg_robot_model (the runtime's RobotModel): the robot's name, sizes and
// parameter names, the functions' names and shapes, and one pointer per table function, in
// table order. Guarded, so that every generated <robot>.h can carry it (they stay
// self-contained) next to common/abi/dynreg_robot_model.h. It defines DYNREG_ABI_FINGERPRINT,
// a hash of the struct's text, which the loader compares before it trusts a cached library.
std::string robot_model_struct();
// common/abi/dynreg_robot_model.h: the struct as a file of its own.
std::string robot_model_header();
// The Python method table (python/src/robot.cpp includes it): one def_abi line per function.
std::string python_bindings();
// _dynreg.pyi: `stub_template` with the line "    # @DYNREG_ABI_METHODS@" replaced by one
// method stub per function (std::invalid_argument if the template has no such line).
std::string python_stubs(const std::string& stub_template);
// README's ABI block, between its markers (tests/generator compares it with README.md).
std::string readme_abi_block();

}  // namespace dynreg::gen
