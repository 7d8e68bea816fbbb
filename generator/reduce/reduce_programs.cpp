// Stage 4, second half: every program of the derivation expressed in the base parameters pi.
#include "reduce.hpp"

#include "abi_table.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace dynreg::gen {

using GiNaC::ex;

namespace {

// Y = Y_std[:, lead] Minv: output (i, d) = sum_k Minv(k, d) * output (i, lead_k) of `std`, which
// has `cols` outputs per row. The steps are kept; those of non-lead columns are dead code the
// optimizer drops. The outputs are grouped as the standard columns are (grouped_blocks, as in
// derive's column_blocks), by what their first lead column belongs to ("link 3: pi9 pi10 ...").
Program recombined(const Model& m, const Program& std_prog, int rows, int cols, const BaseParameters& bp, const std::string& lhs) {
  Program r = std_prog;
  r.outputs.clear();
  const int p = bp.p();
  std::vector<std::string> subjects;
  for (int d = 0; d < p; ++d) {
    size_t k = 0;
    while (k + 1 < bp.lead.size() && bp.Minv(k, d).is_zero()) ++k;
    subjects.push_back(m.column_subject(bp.lead[k]));
  }
  const std::vector<int> block = grouped_blocks(r.blocks, subjects, bp.names);
  for (int i = 0; i < rows; ++i)
    for (int d = 0; d < p; ++d) {
      ex y = 0;
      for (size_t k = 0; k < bp.lead.size(); ++k) {
        ex wgt = bp.Minv(k, d);
        if (!wgt.is_zero()) y += wgt * std_prog.outputs[i * cols + bp.lead[k]].value;
      }
      std::string where = rows > 1 ? fmt::format("row {}, {}", i + 1, bp.names[d]) : bp.names[d];
      r.outputs.push_back(Output{fmt::format("{}[{}]", lhs, i * p + d), y.expand(), where, block[d]});
    }
  return r;
}

// theta*(pi): the lead standard parameters carry Minv pi, every other one is zero, so that
// P theta* = pi and any function of theta that depends on P theta only takes its value at pi.
GiNaC::exmap theta_star(const Model& m, const BaseParameters& bp, const std::vector<GiNaC::realsymbol>& pi) {
  GiNaC::exmap sub;
  for (int j = 0; j < m.N(); ++j) sub[m.theta[j]] = 0;
  for (size_t k = 0; k < bp.lead.size(); ++k) {
    ex v = 0;
    for (int d = 0; d < bp.p(); ++d) v += bp.Minv(k, d) * pi[d];
    sub[m.theta[bp.lead[k]]] = v;
  }
  return sub;
}

Program substituted(const Model& m, const Program& prog, const GiNaC::exmap& sub) {
  return simplified(prog, sub, [&](const ex& e) { return m.canon(e); });
}

Program constants(const std::string& lhs, const std::vector<ex>& values, const std::vector<std::string>& what) {
  Program r;
  for (size_t k = 0; k < values.size(); ++k) r.outputs.push_back(Output{fmt::format("{}[{}]", lhs, k), values[k], what[k]});
  return r;
}

}  // namespace

// Every table function the derivation gave, in pi, by what its output is: a regressor (an output
// with a column or an entry per base parameter) has its columns recombined; a function of the
// parameters (an input pi) gets theta = theta*(pi); the kinematics and Y_std are kept.
BasePrograms express_in_base_parameters(const Model& m, const DerivedPrograms& d, const BaseParameters& bp) {
  BasePrograms b;
  const int N = m.N(), p = bp.p();
  std::vector<GiNaC::realsymbol> pi, theta;
  for (int k = 0; k < p; ++k) pi.emplace_back(fmt::format("pi_{}", k + 1));
  for (int j = 0; j < N; ++j) theta.emplace_back(fmt::format("theta_{}", j));
  b.parts = d.parts;
  b.task = d.task;
  b.arguments = d.arguments;
  b.arguments["pi"] = pi;
  b.arguments["theta"] = theta;
  {
    GiNaC::exmap th;
    for (int j = 0; j < N; ++j) th[m.theta[j]] = theta[j];
    std::vector<ex> values(p);
    for (int k = 0; k < p; ++k) values[k] = bp.values[k].subs(th);
    b.programs["base_parameters"] = constants("pi", values, bp.names);
  }
  b.programs["nominal_standard_parameters"] =
      constants("theta", nominal_standard_parameters(m, &b.nominal_complete), m.theta_names);
  const GiNaC::exmap sub = theta_star(m, bp, pi);
  for (const abi::Function& f : abi::abi_table()) {
    const auto derived = d.programs.find(f.name);
    if (b.programs.count(f.name) || derived == d.programs.end()) continue;
    const abi::Arg& out = abi::output(f);
    bool reads_pi = false;
    for (const abi::Arg& a : f.args) reads_pi = reads_pi || (a.kind == abi::Arg::in && a.name == std::string("pi"));
    Program& r = b.programs[f.name];
    if (out.cols == abi::Dim::p || out.rows == abi::Dim::p) {
      const int rows = out.rows == abi::Dim::p ? 1 : out.rows == abi::Dim::m ? d.task.m : m.n;
      r = recombined(m, derived->second, rows, N, bp, out.name);
    } else if (reads_pi) {
      r = substituted(m, derived->second, sub);
    } else {
      r = derived->second;
    }
  }
  return b;
}

const Program& BasePrograms::program(const std::string& name) const {
  const auto it = programs.find(name);
  if (it == programs.end()) throw std::logic_error("no program in pi for the ABI function '" + name + "'");
  return it->second;
}

}  // namespace dynreg::gen
