#pragma once
// dynreg.excite, dynreg.simulate, dynreg.identify: the `dynreg excite|simulate|identify` commands
// (cli/identify_files.hpp, identify/) on NumPy arrays, with the same defaults, the same
// computations and, when asked for, the same files.
#include <pybind11/pybind11.h>

namespace dynreg::python {

namespace py = pybind11;

// Registers the three functions in `m`.
void bind_identify(py::module_& m);

}  // namespace dynreg::python
