#pragma once
// dynreg.Robot: a robot loaded at run time (loader/robot_loader.hpp), with every function of its
// C ABI as a method taking NumPy arrays, single or batched (arrays.hpp).
#include "arrays.hpp"
#include "parse.hpp"
#include "robot_loader.hpp"

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

namespace dynreg::python {

struct Robot {
  loader::LoadedRobot loaded;
  std::string file;  // the robot file it was loaded from
  gen::ChainSelection chain;  // the chain picked out of a URDF (empty: the default)
  Sizes sizes() const { return {loaded.dof(), loaded.num_base(), loaded.num_std()}; }
};

// A C ABI function this robot does not have (RobotModel member null): dynreg.Error in Python.
struct NotEmitted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Registers dynreg.Robot (its properties and one method per C ABI function) in `m`.
void bind_robot(py::module_& m);

}  // namespace dynreg::python
