#pragma once
// dynreg.Robot: a robot loaded at run time (loader/robot_loader.hpp), with every function of its
// C ABI as a method taking NumPy arrays, single or batched (arrays.hpp).
#include "arrays.hpp"
#include "parse.hpp"
#include "robot_loader.hpp"

#include <pybind11/pybind11.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace dynreg::python {

// What excite/simulate/identify need of the robot file is kept from the load, from the very bytes
// the compiled library was generated from: a file edited or a directory changed after the load
// cannot mix another robot's description with this robot's code.
struct Robot {
  loader::LoadedRobot loaded;
  std::string file;      // the robot file's path as given (for messages and result.json)
  std::string absolute;  // the same, absolute (the working directory may change after the load)
  std::string text;      // its bytes
  std::shared_ptr<const gen::RobotDescription> description;
  Sizes sizes() const { return {loaded.dof(), loaded.num_base(), loaded.num_std()}; }
};

// Loads `file` (`opt.base`, `opt.tip`: the chain of a URDF) as a Robot; LoadError if the file
// changed between reading it and the loader's reading it.
Robot load(const std::string& file, const loader::LoadOptions& opt);

// A C ABI function this robot does not have (RobotModel member null): dynreg.Error in Python.
struct NotEmitted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Registers dynreg.Robot (its properties and one method per C ABI function) in `m`.
void bind_robot(py::module_& m);

}  // namespace dynreg::python
