// The extension module dynreg._dynreg (re-exported by dynreg/__init__.py): load, Robot, info,
// generate, excite, simulate, identify, the exceptions. Docstrings start with the signature; dynreg/_dynreg.pyi has the types.
#include "identify.hpp"
#include "identify_files.hpp"
#include "info.hpp"
#include "pipeline.hpp"
#include "robot.hpp"

#include <pybind11/stl.h>

namespace py = pybind11;
using namespace dynreg;
using python::path_text;

namespace {

// A URDF chain selection from load(base=, tip=) and the like (None: the default).
gen::ChainSelection chain_of(const py::object& base, const py::object& tip) {
  const auto text = [](const py::object& o, const char* name) {
    if (o.is_none()) return std::string();
    if (!py::isinstance<py::str>(o))
      throw py::type_error(std::string(name) + " must be a link name (str), got " + std::string(py::str(py::type::of(o).attr("__name__"))));
    return o.cast<std::string>();
  };
  return {text(base, "base"), text(tip, "tip")};
}

}  // namespace

PYBIND11_MODULE(_dynreg, m) {
  py::options options;
  options.disable_function_signatures();  // each docstring starts with its own, with array shapes
  m.doc() = "dynreg: robot file -> exact base parameters and generated dynamics code, from Python.";
  m.attr("__version__") = DYNREG_VERSION;

  // Exception types live as long as the process (never decref'd at exit, after Python is gone).
  static PyObject* const error =
      PyErr_NewExceptionWithDoc("dynreg.Error", "Base class of dynreg's errors.", PyExc_Exception, nullptr);
  static PyObject* const robot_file_error = PyErr_NewExceptionWithDoc(
      "dynreg.RobotFileError", "The robot file is bad; the message is the CLI's 'file:line:column: what is wrong'.",
      error, nullptr);
  static PyObject* const load_error = PyErr_NewExceptionWithDoc(
      "dynreg.LoadError", "The robot could not be compiled or loaded (no cache folder, compiler failure, dlopen).",
      error, nullptr);
  static PyObject* const data_error = PyErr_NewExceptionWithDoc(
      "dynreg.DataError", "A joint log for identification is bad; for a CSV the message is the CLI's 'file:line:column: ...'.",
      py::make_tuple(py::handle(error), py::handle(PyExc_ValueError)).release().ptr(), nullptr);
  static PyObject* const identification_warning = PyErr_NewExceptionWithDoc(
      "dynreg.IdentificationWarning", "identify(): a base parameter is badly excited by the data (its estimate is unreliable).",
      PyExc_UserWarning, nullptr);
  static PyObject* const robot_file_warning = PyErr_NewExceptionWithDoc(
      "dynreg.RobotFileWarning",
      "load(), generate(): what the CLI prints as a warning for a robot file (a decimal snapped to an exact angle, a link\n"
      "merged, an inertia kept as given), 'file:line:column: warning: ...'.",
      PyExc_UserWarning, nullptr);
  if (!error || !robot_file_error || !load_error || !data_error || !identification_warning || !robot_file_warning)
    throw py::error_already_set();
  m.attr("Error") = py::handle(error);
  m.attr("RobotFileError") = py::handle(robot_file_error);
  m.attr("LoadError") = py::handle(load_error);
  m.attr("DataError") = py::handle(data_error);
  m.attr("IdentificationWarning") = py::handle(identification_warning);
  m.attr("RobotFileWarning") = py::handle(robot_file_warning);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const loader::RobotFileError& e) {
      PyErr_SetString(robot_file_error, e.what());
    } catch (const InputError& e) {
      PyErr_SetString(robot_file_error, e.what());
    } catch (const loader::LoadError& e) {
      PyErr_SetString(load_error, e.what());
    } catch (const python::NotEmitted& e) {
      PyErr_SetString(error, e.what());
    } catch (const ident::DataError& e) {
      PyErr_SetString(data_error, e.what());
    } catch (const identify_files::NoExcitation& e) {
      PyErr_SetString(error, e.what());
    }
  });

  python::bind_robot(m);
  python::bind_identify(m);

  // The generator and the loader keep the GIL: GiNaC is not thread-safe, so two Python threads
  // must not derive at once. Evaluations release it (robot.cpp).
  m.def(
      "load",
      [](const py::object& path, const py::object& base, const py::object& tip, const py::object& cache_dir,
         const py::object& compiler) {
        loader::LoadOptions opt;
        if (!cache_dir.is_none()) opt.cache_dir = path_text(cache_dir);
        if (!compiler.is_none()) opt.compiler = py::str(compiler);
        const gen::ChainSelection chain = chain_of(base, tip);
        opt.base = chain.base, opt.tip = chain.tip;
        return python::load(path_text(path), opt);
      },
      py::arg("path"), py::kw_only(), py::arg("base") = py::none(), py::arg("tip") = py::none(),
      py::arg("cache_dir") = py::none(), py::arg("compiler") = py::none(),
      "load(path, *, base=None, tip=None, cache_dir=None, compiler=None) -> Robot\n\n"
      "Loads a robot file: generates its code, compiles it into a shared library and opens it. The\n"
      "library is cached in cache_dir (default: default_cache_dir()) under the SHA-256 of the file's\n"
      "bytes (and of the chain picked) and the dynreg version, so a second load of the same file opens\n"
      "it without generating or compiling, and an edited file is rebuilt. Safe when several processes\n"
      "load the same robot at once. base, tip: the chain's first and last links in a URDF tree (the\n"
      "CLI's --base, --tip; default: the root, and the end of the only chain). compiler: the C++\n"
      "compiler (default: the one dynreg was built with).\n"
      "Raises RobotFileError ('file:line:column: ...') for a bad robot file, LoadError otherwise;\n"
      "warns (RobotFileWarning) what the CLI warns about the file.");
  m.def("default_cache_dir", &loader::default_cache_dir,
        "default_cache_dir() -> str\n\n$XDG_CACHE_HOME/dynreg, else $HOME/.cache/dynreg.");
  m.def(
      "info",
      [](const py::object& path, const py::object& base, const py::object& tip) {
        return python::robot_info(path_text(path), chain_of(base, tip));
      },
      py::arg("path"), py::kw_only(), py::arg("base") = py::none(), py::arg("tip") = py::none(),
      "info(path, *, base=None, tip=None) -> dict\n\n"
      "What `dynreg info` prints, as data: name, dof, the standard and base parameter names, the\n"
      "base-parameter definitions as text ('base_parameter_definitions') and as the exact matrix P\n"
      "with pi = P theta ('P': rows of fractions.Fraction, or the exact expression as a str where an\n"
      "entry is irrational; 'P_float': the same as a (p, N) float64 array), the unidentifiable\n"
      "standard parameters, how the base set was decided, the joint limits, the decimals taken as\n"
      "exact ('snaps'), the functions not emitted and why ('not_emitted'), operation counts and\n"
      "stage timings. base, tip: as for load().\n"
      "Raises RobotFileError for a bad robot file.");
  m.def(
      "generate",
      [](const py::object& path, const py::object& out_dir, const py::object& base, const py::object& tip) {
        return python::generate(path_text(path), chain_of(base, tip), path_text(out_dir));
      },
      py::arg("path"), py::arg("out_dir"), py::kw_only(), py::arg("base") = py::none(), py::arg("tip") = py::none(),
      "generate(path, out_dir, *, base=None, tip=None) -> list[str]\n\n"
      "Writes out_dir/<robot>.h (the C ABI), <robot>.cpp and <robot>.hpp, as `dynreg generate\n"
      "path -o out_dir` does (atomically: on failure nothing is written), and returns their paths.\n"
      "base, tip: as for load().\n"
      "Raises RobotFileError for a bad robot file, OSError if the files cannot be written; warns\n"
      "(RobotFileWarning) what the CLI warns about the file.");
}
