#include "robot.hpp"
#include "info.hpp"

#include <pybind11/stl.h>

#include <array>
#include <algorithm>
#include <filesystem>
#include <deque>
#include <limits>
#include <tuple>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace dynreg::python {
namespace {

// The shape of a generated function: K inputs (arrays `const double*`, or scalars `double`), then
// M output arrays (`double*`); returns void, or an int status handed back to Python next to the
// outputs.
template <class F>
struct AbiFunction;
template <class R, class... A>
struct AbiFunction<R (*)(A...)> {
  static constexpr size_t outputs = (0 + ... + std::is_same_v<A, double*>);
  static constexpr size_t inputs = sizeof...(A) - outputs;
  using Result = R;
  // Whether argument i is a scalar.
  static constexpr std::array<bool, sizeof...(A)> scalar{std::is_same_v<A, double>...};
};

// Argument i of a call: the row's pointer into input array i, scalar i, or output i - K.
template <class T>
struct Argument;
template <>
struct Argument<const double*> {
  static const double* get(const double* const* arrays, const double*, double* const*, size_t, size_t i) { return arrays[i]; }
};
template <>
struct Argument<double> {
  static double get(const double* const*, const double* scalars, double* const*, size_t, size_t i) { return scalars[i]; }
};
template <>
struct Argument<double*> {
  static double* get(const double* const*, const double*, double* const* outs, size_t K, size_t i) { return outs[i - K]; }
};

template <class R, class... A, size_t... I>
R call(R (*f)(A...), const double* const* arrays, const double* scalars, double* const* outs, std::index_sequence<I...>) {
  (void)arrays, (void)scalars, (void)outs;  // unused when the function has no inputs
  constexpr size_t K = AbiFunction<R (*)(A...)>::inputs;
  return f(Argument<std::tuple_element_t<I, std::tuple<A...>>>::get(arrays, scalars, outs, K, I)...);
}

// Checks the K arguments against `sig`, evaluates f once or once per batch row (in C++, without
// the GIL: nothing here touches Python objects), and returns the output array, or the tuple of
// them for a function with several (with the status codes for a function that returns int:
// (out..., status) with status an int or a (B,) array; a new output is then filled with NaN
// first, so the rows whose status is 1 read NaN). out=: the array, or the tuple of arrays.
template <class F, size_t K>
py::object evaluate(F f, const Robot& r, const char* name, const Signature& sig, const std::array<py::handle, K>& args,
                    const py::object& out_arg) {
  using Result = typename AbiFunction<F>::Result;
  constexpr size_t M = AbiFunction<F>::outputs;
  if (!f)
    throw NotEmitted(r.loaded.model().name + std::string("_") + name +
                     " was not generated for this robot (dynreg.info(path)['not_emitted'] gives the reason)");
  const Sizes sizes = r.sizes();
  std::vector<Input> in(K);
  std::array<double, K + 1> scalars{};  // (+1: no zero-length array when K = 0)
  for (size_t i = 0; i < K; ++i) {
    if (sig.inputs[i].scalar) scalars[i] = check_scalar(args[i], sig.inputs[i]);
    else in[i] = check_input(args[i], sig.inputs[i].name, sizes(sig.inputs[i].rows));
  }
  const py::ssize_t batch = common_batch(in, sig);
  std::array<py::object, M> given;
  if (M == 1) given[0] = out_arg;
  else if (out_arg.is_none()) given.fill(py::none());
  else {
    if (!py::isinstance<py::tuple>(out_arg) && !py::isinstance<py::list>(out_arg))
      throw py::value_error(std::string("argument 'out' of ") + name + " must be a tuple of " + std::to_string(M) + " arrays, got " +
                            std::string(py::str(py::type::of(out_arg).attr("__name__"))));
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(out_arg);
    if (seq.size() != M)
      throw py::value_error(std::string("argument 'out' of ") + name + " must be a tuple of " + std::to_string(M) + " arrays, got " +
                            std::to_string(seq.size()));
    for (size_t j = 0; j < M; ++j) given[j] = seq[j];
  }
  std::array<py::array_t<double>, M> out;
  std::array<py::ssize_t, M> out_size{};
  std::array<double*, M> o{};
  for (size_t j = 0; j < M; ++j) {
    const ArraySpec& spec = sig.outputs[j];
    out[j] = output(spec, sizes, batch, given[j], M == 1 ? "out" : "out[" + std::to_string(j) + "]");
    if constexpr (!std::is_void_v<Result>)
      if (given[j].is_none()) std::fill_n(out[j].mutable_data(), out[j].size(), std::numeric_limits<double>::quiet_NaN());
    out_size[j] = sizes(spec.rows) * (spec.matrix ? sizes(spec.cols) : 1);
    o[j] = out[j].mutable_data();
  }
  const py::ssize_t rows = batch < 0 ? 1 : batch;
  std::array<const double*, K + 1> base{};
  std::array<py::ssize_t, K + 1> step{};  // 0: one vector shared by every row (or a scalar)
  for (size_t i = 0; i < K; ++i)
    if (!sig.inputs[i].scalar) base[i] = in[i].array.data(), step[i] = in[i].batch < 0 ? 0 : in[i].length;
  std::vector<int> status(std::is_void_v<Result> ? 0 : static_cast<size_t>(rows));
  {
    py::gil_scoped_release nogil;
    std::array<const double*, K + 1> at = base;
    std::array<double*, M> to = o;
    for (py::ssize_t b = 0; b < rows; ++b) {
      if constexpr (std::is_void_v<Result>) call(f, at.data(), scalars.data(), to.data(), std::make_index_sequence<K + M>{});
      else status[static_cast<size_t>(b)] = call(f, at.data(), scalars.data(), to.data(), std::make_index_sequence<K + M>{});
      for (size_t i = 0; i < K; ++i) at[i] += step[i];
      for (size_t j = 0; j < M; ++j) to[j] += out_size[j];
    }
  }
  py::list results;
  for (size_t j = 0; j < M; ++j) results.append(std::move(out[j]));
  if constexpr (!std::is_void_v<Result>) {
    if (batch < 0) results.append(py::int_(status[0]));
    else results.append(py::array_t<int>(static_cast<py::ssize_t>(status.size()), status.data()));
  }
  if (results.size() == 1) return results[0];
  return py::tuple(results);
}

// The signatures stay alive as long as the module (the methods point to them).
std::deque<Signature>& signatures() {
  static std::deque<Signature> s;
  return s;
}

std::string size_text(Size s) {
  switch (s) {
    case Size::n: return "n";
    case Size::p: return "p";
    case Size::N: return "N";
    case Size::three: return "3";
    case Size::six: return "6";
  }
  return "?";
}
std::string shape_doc(const ArraySpec& a) {
  return "(" + size_text(a.rows) + (a.matrix ? ", " + size_text(a.cols) + ")" : ",)");
}

// "name(self, q, qd) -> numpy.ndarray", the shapes, the description and the batch rule.
std::string docstring(const char* name, const Signature& sig, const char* doc, const std::string& result) {
  std::string s = std::string(name) + "(self";
  for (const auto& a : sig.inputs) s += ", " + a.name;
  s += ", *, out=None) -> " + result + "\n\n" + doc + "\n\n";
  for (const auto& a : sig.inputs)
    s += "  " + a.name + ": " + (a.scalar ? std::string(a.positive ? "float > 0" : "float") + " (one for every row)" : shape_doc(a) + " or (B, " + size_text(a.rows) + ")") + "\n";
  for (const ArraySpec& o : sig.outputs)
    s += "  returns " + o.name + ": " + shape_doc(o) + ", or (B, " + shape_doc(o).substr(1) + " if any argument is a batch of B rows" +
         (sig.outputs.size() > 1 ? " (the outputs in this order, as a tuple)" : "") + "\n";
  s += "(n = dof, p = number of base parameters, N = number of standard parameters; arrays of float64,\n"
       "row-major. A single vector next to batches is used for every row. The loop over the rows runs\n"
       "in C++ without the GIL. out: an array of the result's shape (C-contiguous float64; a tuple of\n"
       "them for a function with several outputs) to write\n"
       "into and return instead of a new one.)";
  return s;
}

template <size_t>
using Arg = py::object;

template <auto Member, size_t... I>
void define(py::class_<Robot>& c, const char* name, const Signature* sig, const std::string& doc,
            std::index_sequence<I...>) {
  c.def(
      name,
      [name, sig](const Robot& r, Arg<I>... a, const py::object& out) {
        const std::array<py::handle, sizeof...(I)> args{a...};
        return evaluate(r.loaded.model().*Member, r, name, *sig, args, out);
      },
      py::arg(sig->inputs[I].name.c_str())..., py::kw_only(), py::arg("out") = py::none(), doc.c_str());
}

// One method per C ABI function: `Member` is its pointer in RobotModel, `signature` its arrays
// ("q[n], qd[n], qdd[n] -> Y[n,p]"), checked against the C function's arity when the module loads.
template <auto Member>
void def_abi(py::class_<Robot>& c, const char* name, const char* signature, const char* doc) {
  using F = std::remove_const_t<std::remove_reference_t<decltype(std::declval<const RobotModel&>().*Member)>>;
  constexpr size_t K = AbiFunction<F>::inputs;
  const Signature* sig = &signatures().emplace_back(parse_signature(signature));
  if (sig->inputs.size() != K) throw std::logic_error(std::string("binding table: ") + name + " takes " + std::to_string(K) + " inputs");
  for (size_t i = 0; i < K; ++i)
    if (sig->inputs[i].scalar != AbiFunction<F>::scalar[i])
      throw std::logic_error(std::string("binding table: argument ") + sig->inputs[i].name + " of " + name + " is " +
                             (AbiFunction<F>::scalar[i] ? "a scalar" : "an array"));
  std::string arrays;
  for (size_t j = 0; j < AbiFunction<F>::outputs; ++j) arrays += j ? ", numpy.ndarray" : "numpy.ndarray";
  const bool several = AbiFunction<F>::outputs > 1;
  if (sig->outputs.size() != AbiFunction<F>::outputs)
    throw std::logic_error(std::string("binding table: ") + name + " has " + std::to_string(AbiFunction<F>::outputs) + " outputs");
  const std::string result = std::is_void_v<typename AbiFunction<F>::Result> ? (several ? "tuple[" + arrays + "]" : arrays)
                                                                             : "tuple[" + arrays + ", int | numpy.ndarray]";
  define<Member>(c, name, sig, docstring(name, *sig, doc, result), std::make_index_sequence<K>{});
}

// The C ABI: one method per function of the ABI table (generator/abi_table/abi_table.cpp), printed at build
// time by `dynreg abi --python-bindings` (def_abi checks each line against RobotModel's pointer).
void bind_abi(py::class_<Robot>& c) {
#include "abi_bindings.inc"
}

// W = [Y(row 0); Y(row 1); ...] (B*n, p): the batch of method `of`'s matrices stacked for least squares.
void def_stacked(py::class_<Robot>& c, const char* name, const char* of) {
  c.def(
      name,
      [of](py::object self, py::object q, py::object qd, py::object qdd) {
        py::array Y = self.attr(of)(q, qd, qdd);
        if (Y.ndim() == 2) return Y;
        return Y.reshape({Y.shape(0) * Y.shape(1), Y.shape(2)});  // a view: no copy
      },
      py::arg("q"), py::arg("qd"), py::arg("qdd"),
      (std::string(name) + "(self, q, qd, qdd) -> numpy.ndarray\n\n" +
       "The inverse-dynamics regressors of B samples stacked into W of shape (B*n, p), rows\n"
       "b*n .. b*n+n-1 being Y(q[b], qd[b], qdd[b]), for least squares: W pi = [tau[0]; tau[1]; ...].\n\n"
       "  q, qd, qdd: (B, n) (or (n,): W is then Y itself, (n, p))")
          .c_str());
}

}  // namespace

Robot load(const std::string& file, const loader::LoadOptions& opt) {
  // The file is read and parsed once: the loader takes the bytes (its cache key) and the
  // description (what it generates on a cache miss).
  std::string text = gen::read_robot_file_text(file);  // InputError: RobotFileError in Python
  auto description = std::make_shared<const gen::RobotDescription>(gen::parse_robot_source(text, file, {opt.base, opt.tip}));
  warn_robot_file(description->warnings);
  loader::LoadedRobot loaded = loader::load_robot(file, text, *description, opt);
  return {std::move(loaded), file, std::filesystem::absolute(file).string(), std::move(text), std::move(description)};
}

void bind_robot(py::module_& m) {
  py::class_<Robot> c(m, "Robot",
                      "A robot loaded with dynreg.load(): its generated code, compiled and cached, with every\n"
                      "function of the C ABI as a method on NumPy arrays, single (n,) or batched (B, n).");
  c.def_property_readonly("name", [](const Robot& r) { return std::string(r.loaded.model().name); },
                          "The robot's name (the prefix of its C symbols).");
  c.def_property_readonly("dof", [](const Robot& r) { return r.loaded.dof(); }, "Degrees of freedom n.");
  c.def_property_readonly("num_base_parameters", [](const Robot& r) { return r.loaded.num_base(); },
                          "Number p of base parameters pi.");
  c.def_property_readonly("num_standard_parameters", [](const Robot& r) { return r.loaded.num_std(); },
                          "Number N of standard parameters theta.");
  c.def_property_readonly("base_parameter_names", [](const Robot& r) { return r.loaded.base_parameter_names(); },
                          "Names of the base parameters pi_1..pi_p, in column order of the regressors.");
  c.def_property_readonly("standard_parameter_names", [](const Robot& r) { return r.loaded.standard_parameter_names(); },
                          "Names of the standard parameters theta (m1, mx1, ..., Izz1, m2, ..., Im<j>, fv<j>, fc<j>).");
  c.def_property_readonly("file", [](const Robot& r) { return r.file; }, "The robot file it was loaded from.");
  c.def_property_readonly(
      "chain",
      [](const Robot& r) {
        const gen::RobotDescription& d = *r.description;
        return d.chain_base.empty() ? py::object(py::none()) : py::object(py::make_tuple(d.chain_base, d.chain_tip));
      },
      "(base, tip): the links of the URDF tree the robot's chain runs between, or None for a robot file.");
  c.def_property_readonly("library_path", [](const Robot& r) { return r.loaded.library_path(); },
                          "The compiled robot.so in the cache.");
  c.def_property_readonly("compiled_now", [](const Robot& r) { return r.loaded.compiled_now(); },
                          "True if this load generated and compiled the code, False if it came from the cache.");
  c.def_property_readonly(
      "has_task_functions", [](const Robot& r) { return r.loaded.model().task_regressor != nullptr; },
      "True if the robot has task_regressor and task_velocity (n = 3 or 6; dynreg.info(path)['not_emitted']\n"
      "says why not otherwise).");
  c.def("__repr__", [](const Robot& r) {
    return "<dynreg.Robot '" + std::string(r.loaded.model().name) + "': n=" + std::to_string(r.loaded.dof()) +
           ", p=" + std::to_string(r.loaded.num_base()) + ", N=" + std::to_string(r.loaded.num_std()) + ">";
  });
  bind_abi(c);
  def_stacked(c, "stacked_regressor_id", "regressor_id");
}

}  // namespace dynreg::python
