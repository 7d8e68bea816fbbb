#pragma once
// dynreg.info() and dynreg.generate(): the generator pipeline (generator/pipeline.hpp) seen from
// Python. info returns as data what `dynreg info` prints; generate writes what `dynreg generate`
// writes.
#include "parse.hpp"

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace dynreg::python {

namespace py = pybind11;

py::dict robot_info(const std::string& robot_file, const gen::ChainSelection& chain);
py::list generate(const std::string& robot_file, const gen::ChainSelection& chain, const std::string& out_dir);
// Each of a robot file's warnings (RobotDescription::warnings) as a dynreg.RobotFileWarning.
void warn_robot_file(const std::vector<std::string>& warnings);

}  // namespace dynreg::python
