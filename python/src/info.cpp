#include "info.hpp"

#include "exact_text.hpp"
#include "pipeline.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace dynreg::python {
namespace {

using exact::text;

// An exact entry of P: a fractions.Fraction when rational (every robot with rational geometry),
// else the exact expression as text ("1/2*sqrt(3)").
py::object exact(const GiNaC::ex& e, const py::object& fraction) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(e);
    if (x.is_rational()) {
      const py::int_ num(py::reinterpret_steal<py::object>(PyLong_FromString(text(x.numer()).c_str(), nullptr, 10)));
      const py::int_ den(py::reinterpret_steal<py::object>(PyLong_FromString(text(x.denom()).c_str(), nullptr, 10)));
      return fraction(num, den);
    }
  }
  return py::str(text(e));
}

py::dict op_count(const gen::OpCount& c) {
  py::dict d;
  d["mul"] = c.mul, d["add"] = c.add, d["calls"] = c.calls;
  return d;
}

// Per joint, the limits the robot file gives (SI): {"name", "position": (min, max), "velocity",
// "acceleration", "effort"}, each None where not given.
py::list joint_limits(const gen::RobotDescription& d) {
  const auto value = [](const std::optional<double>& v) { return v ? py::object(py::float_(*v)) : py::object(py::none()); };
  py::list out;
  for (const auto& j : d.joints) {
    py::dict l;
    l["name"] = j.name;
    const gen::JointLimits none;
    const gen::JointLimits& g = j.limits ? *j.limits : none;
    l["position"] = g.position_min ? py::object(py::make_tuple(*g.position_min, *g.position_max)) : py::object(py::none());
    l["velocity"] = value(g.velocity), l["acceleration"] = value(g.acceleration), l["effort"] = value(g.effort);
    out.append(l);
  }
  return out;
}

}  // namespace

py::dict robot_info(const std::string& robot_file, const gen::ChainSelection& chain) {
  const gen::PipelineResult r = gen::run_pipeline(robot_file, chain, gen::EmitOptions{});
  const gen::Model& m = r.model;
  const gen::BaseParameters& b = r.base;
  const py::object fraction = py::module_::import("fractions").attr("Fraction");
  py::dict info;
  info["name"] = m.name;
  info["file"] = robot_file;
  info["dof"] = m.n;
  info["num_standard_parameters"] = m.N();
  info["num_base_parameters"] = b.p();
  info["standard_parameter_names"] = m.theta_names;
  info["base_parameter_names"] = b.names;
  info["declared"] = b.declared;
  py::list definitions, P;
  py::array_t<double> P_float({static_cast<py::ssize_t>(b.p()), static_cast<py::ssize_t>(m.N())});
  auto Pf = P_float.mutable_unchecked<2>();
  for (int i = 0; i < b.p(); ++i) {
    definitions.append(gen::linear_combination_text(m, b.P, i));
    py::list row;
    for (int j = 0; j < m.N(); ++j) {
      const GiNaC::ex e = b.P(static_cast<unsigned>(i), static_cast<unsigned>(j));
      row.append(exact(e, fraction));
      Pf(i, j) = exact::to_double(e);
    }
    P.append(row);
  }
  info["base_parameter_definitions"] = definitions;
  info["P"] = P;
  info["P_float"] = P_float;
  py::list unidentifiable;
  for (int j : b.unidentifiable) unidentifiable.append(m.theta_names[static_cast<size_t>(j)]);
  info["unidentifiable"] = unidentifiable;
  info["decision"] = b.decision == gen::BaseParameters::Decision::modular ? "modular" : "rational";
  info["samples"] = b.samples;
  py::dict ops;
  for (const auto& s : r.code.stats) {
    py::dict d;
    d["before"] = op_count(s.before), d["after"] = op_count(s.after);
    ops[py::str(s.name)] = d;
  }
  info["operation_counts"] = ops;
  py::dict seconds;
  seconds["parse"] = r.seconds_parse, seconds["derive"] = r.seconds_derive, seconds["reduce"] = r.seconds_reduce;
  seconds["optimize"] = r.seconds_optimize, seconds["emit"] = r.seconds_emit, seconds["total"] = r.seconds_total();
  info["seconds"] = seconds;
  py::dict not_emitted;  // function name -> why (the header's "not emitted" comment)
  for (const auto& f : r.functions)
    if (!f.absent.empty()) not_emitted[py::str(f.name)] = f.absent;
  info["not_emitted"] = not_emitted;
  info["joint_limits"] = joint_limits(r.desc);
  info["snaps"] = r.desc.snaps;
  info["chain"] = r.desc.chain_base.empty() ? py::object(py::none()) : py::object(py::make_tuple(r.desc.chain_base, r.desc.chain_tip));
  info["warnings"] = r.desc.warnings;
  return info;
}

void warn_robot_file(const std::vector<std::string>& warnings) {
  if (warnings.empty()) return;
  const py::object warn = py::module_::import("warnings").attr("warn");
  const py::object category = py::module_::import("dynreg._dynreg").attr("RobotFileWarning");
  for (const auto& w : warnings) warn(w, category, 2);  // attributed to the caller of load() / generate()
}

py::list generate(const std::string& robot_file, const gen::ChainSelection& chain, const std::string& out_dir) {
  const gen::PipelineResult r = gen::run_pipeline(robot_file, chain, gen::EmitOptions{});
  warn_robot_file(r.desc.warnings);
  try {
    gen::write_files(out_dir, r.code.files);
  } catch (const std::exception& e) {  // as the CLI's exit code 3: the output cannot be written
    PyErr_SetString(PyExc_OSError, e.what());
    throw py::error_already_set();
  }
  py::list written;
  for (const auto& f : r.code.files) written.append((std::filesystem::path(out_dir) / f.name).string());
  return written;
}

}  // namespace dynreg::python
