#include "arrays.hpp"

#include <cctype>
#include <stdexcept>

namespace dynreg::python {

py::ssize_t Sizes::operator()(Size s) const {
  switch (s) {
    case Size::n: return n;
    case Size::p: return p;
    case Size::N: return N;
    case Size::three: return 3;
    case Size::six: return 6;
  }
  return 0;
}

namespace {

Size size_named(const std::string& s, const std::string& text) {
  if (s == "n") return Size::n;
  if (s == "p") return Size::p;
  if (s == "N") return Size::N;
  if (s == "3") return Size::three;
  if (s == "6") return Size::six;
  throw std::logic_error("binding table: unknown size '" + s + "' in '" + text + "'");
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// "Y[n,p]", "q[n]" or "min_abs_det".
ArraySpec parse_array(const std::string& item, const std::string& text) {
  const std::string s = trim(item);
  const size_t open = s.find('['), close = s.find(']');
  if (open == std::string::npos && close == std::string::npos && !s.empty()) {
    ArraySpec a;
    a.scalar = true;
    a.positive = s.size() > 2 && s.compare(s.size() - 2, 2, ">0") == 0;
    a.name = a.positive ? s.substr(0, s.size() - 2) : s;
    return a;
  }
  if (open == std::string::npos || close != s.size() - 1)
    throw std::logic_error("binding table: bad argument '" + s + "' in '" + text + "'");
  ArraySpec a;
  a.name = s.substr(0, open);
  const std::string dims = s.substr(open + 1, close - open - 1);
  const size_t comma = dims.find(',');
  a.rows = size_named(trim(dims.substr(0, comma)), text);
  if (comma != std::string::npos) a.matrix = true, a.cols = size_named(trim(dims.substr(comma + 1)), text);
  return a;
}

// "(6,) or (B, 6)" for the messages.
std::string expected_shapes(py::ssize_t length) {
  const std::string l = std::to_string(length);
  return "(" + l + ",) or (B, " + l + ")";
}

}  // namespace

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string path_text(const py::handle& path) { return py::str(py::module_::import("os").attr("fsdecode")(path)); }

Signature parse_signature(const std::string& text) {
  Signature sig;
  sig.text = text;
  const size_t arrow = text.find("->");
  if (arrow == std::string::npos) throw std::logic_error("binding table: no '->' in '" + text + "'");
  const auto split = [&](const std::string& list, std::vector<ArraySpec>& into) {
    size_t start = 0;
    while (start < list.size()) {
      // Split at the commas between arguments, not at those inside [n,p].
      size_t end = start;
      int depth = 0;
      while (end < list.size() && (list[end] != ',' || depth > 0)) depth += list[end] == '[' ? 1 : list[end] == ']' ? -1 : 0, ++end;
      into.push_back(parse_array(list.substr(start, end - start), text));
      start = end + 1;
    }
  };
  split(trim(text.substr(0, arrow)), sig.inputs);
  split(trim(text.substr(arrow + 2)), sig.outputs);
  if (sig.outputs.empty()) throw std::logic_error("binding table: '" + text + "' has no output");
  for (const ArraySpec& o : sig.outputs)
    if (o.scalar) throw std::logic_error("binding table: the output " + o.name + " of '" + text + "' must be an array");
  return sig;
}

Input check_input(const py::handle& value, const std::string& name, py::ssize_t length) {
  py::array a = py::array::ensure(value);
  if (!a) {
    PyErr_Clear();
    throw py::value_error("argument '" + name + "' must be an array of shape " + expected_shapes(length) + ", got " +
                          std::string(py::str(py::type::of(value).attr("__name__"))));
  }
  // Integers convert exactly; booleans, complex numbers, strings and objects are mistakes.
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error("argument '" + name + "' must be a real (float64) array of shape " + expected_shapes(length) +
                          ", got dtype " + std::string(py::str(a.dtype())));
  if ((a.ndim() != 1 && a.ndim() != 2) || a.shape(a.ndim() - 1) != length)
    throw py::value_error("argument '" + name + "' must have shape " + expected_shapes(length) + ", got " + shape_text(a));
  Input in;
  in.array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);  // no copy if already C-contiguous float64
  if (!in.array) throw py::error_already_set();
  in.length = length;
  in.batch = a.ndim() == 2 ? a.shape(0) : -1;
  return in;
}

double check_scalar(const py::handle& value, const std::string& name) {
  // NumPy's float64 is a float; its integer scalars and Python ints are exact; bool is a mistake.
  const bool number = !PyBool_Check(value.ptr()) &&
                      (PyFloat_Check(value.ptr()) || PyLong_Check(value.ptr()) ||
                       (py::isinstance<py::array>(value) || PyObject_HasAttrString(value.ptr(), "dtype")));
  if (number) {
    const py::array a = py::array::ensure(value);
    if (a && a.ndim() == 0 && (a.dtype().kind() == 'f' || a.dtype().kind() == 'i' || a.dtype().kind() == 'u'))
      return py::reinterpret_borrow<py::object>(value).cast<double>();
    PyErr_Clear();
  }
  throw py::type_error("argument '" + name + "' must be a real number, got " +
                       std::string(py::str(py::type::of(value).attr("__name__"))));
}

double check_scalar(const py::handle& value, const ArraySpec& spec) {
  const double x = check_scalar(value, spec.name);
  if (spec.positive && !(x > 0)) throw py::value_error("argument '" + spec.name + "' must be positive, got " + std::to_string(x));
  return x;
}

py::ssize_t common_batch(const std::vector<Input>& inputs, const Signature& sig) {
  py::ssize_t batch = -1;
  size_t first = 0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (inputs[i].batch < 0) continue;
    if (batch < 0) batch = inputs[i].batch, first = i;
    else if (inputs[i].batch != batch)
      throw py::value_error("argument '" + sig.inputs[i].name + "' has " + std::to_string(inputs[i].batch) +
                            " rows but '" + sig.inputs[first].name + "' has " + std::to_string(batch) +
                            ": every batched argument must have the same number of rows B");
  }
  return batch;
}

py::array_t<double> output(const ArraySpec& out, const Sizes& sizes, py::ssize_t batch, const py::object& given, const std::string& name) {
  std::vector<py::ssize_t> shape;
  if (batch >= 0) shape.push_back(batch);
  shape.push_back(sizes(out.rows));
  if (out.matrix) shape.push_back(sizes(out.cols));
  if (given.is_none()) return py::array_t<double>(shape);
  std::string want = "(";
  for (size_t i = 0; i < shape.size(); ++i) want += (i ? ", " : "") + std::to_string(shape[i]);
  want += shape.size() == 1 ? ",)" : ")";
  const auto is_out = [&] {
    if (!py::isinstance<py::array>(given)) return false;
    const py::array a = py::reinterpret_borrow<py::array>(given);
    if (!a.dtype().is(py::dtype::of<double>()) || !a.writeable() || !(a.flags() & py::array::c_style)) return false;
    if (a.ndim() != static_cast<py::ssize_t>(shape.size())) return false;
    for (size_t i = 0; i < shape.size(); ++i)
      if (a.shape(static_cast<py::ssize_t>(i)) != shape[i]) return false;
    return true;
  };
  if (!is_out()) {
    std::string got;  // what of the four properties fails, the first one
    if (!py::isinstance<py::array>(given)) {
      got = std::string(py::str(py::type::of(given).attr("__name__")));
    } else {
      const py::array a = py::reinterpret_borrow<py::array>(given);
      got = std::string(py::str(given.attr("dtype"))) + " " + shape_text(a);
      if (a.dtype().is(py::dtype::of<double>()) && shape_text(a) == want) {
        if (!a.writeable()) got += ", read-only";
        else if (!(a.flags() & py::array::c_style)) got += ", not C-contiguous (a view or order='F': pass np.ascontiguousarray)";
      }
    }
    throw py::value_error("argument '" + name + "' must be a writable C-contiguous float64 array of shape " + want + ", got " + got);
  }
  return py::reinterpret_borrow<py::array_t<double>>(given);
}

}  // namespace dynreg::python
