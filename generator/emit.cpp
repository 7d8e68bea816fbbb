// Stage 6: emit. Straight-line C++ from the optimized DAGs, and atomic writing of the files.
#include "emit.hpp"

#include "derive_ne.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace dynreg::gen {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

std::string num_text(const ex& c) {
  std::ostringstream os;
  os << c;
  return os.str();
}

// One C function: its inputs (as code variables) and its outputs (lhs, expression).
struct FunctionSpec {
  std::string name;       // without robot prefix, e.g. "regressor"
  std::string signature;  // parameter list
  std::string doc;        // comment lines (without //)
  std::vector<std::pair<std::string, ex>> inputs;  // symbol, C name
  std::vector<std::pair<std::string, ex>> outputs;  // lhs, expression
  // When set (and optimizing), the outputs are computed by this program instead; `outputs`
  // still gives the expanded expressions for the "before" operation count.
  const StraightLineProgram* program = nullptr;
};

class Emitter {
 public:
  Emitter(const Model& m, const EmitOptions& opt) : m_(m), opt_(opt) {}

  // Code variables of a function: the given inputs, then sin/cos of every angle variable.
  std::vector<CodeVar> code_vars(const FunctionSpec& f) const {
    std::vector<CodeVar> vars;
    for (const auto& [cname, sym] : f.inputs) vars.push_back(CodeVar{sym, CodeVar::input, cname, {}});
    for (const auto& a : m_.angles) {
      std::vector<std::pair<int, std::string>> ang;
      for (int j = 0; j < m_.n; ++j)
        if (a.coeff[j] != 0) ang.emplace_back(a.coeff[j], fmt::format("q[{}]", j));
      std::string idx = num_text(a.s).substr(1);
      vars.push_back(CodeVar{a.s, CodeVar::sine, "s" + idx, ang});
      vars.push_back(CodeVar{a.c, CodeVar::cosine, "c" + idx, ang});
    }
    return vars;
  }

  static std::string angle_text(const CodeVar& v) {
    std::string s;
    for (const auto& [c, name] : v.angle) {
      if (s.empty()) s = c < 0 ? "-" + name : name;
      else s += (c < 0 ? " - " : " + ") + name;
      if (std::abs(c) != 1) throw std::logic_error("angle coefficient other than +-1");
    }
    return s;
  }

  std::string body(const FunctionSpec& f, FunctionStats& st) const {
    std::vector<CodeVar> vars = code_vars(f);
    std::vector<ex> exprs;
    for (const auto& [lhs, e] : f.outputs) exprs.push_back(e);
    st.name = f.name;
    st.before = naive_count(exprs, vars);
    // Build the expression DAG from the program (if any) and from the expressions, and keep
    // whichever needs fewer operations: Newton-Euler wins for longer chains, the factored
    // Lagrangian expressions for short ones.
    auto build = [&](bool with_program, std::vector<CodeVar>& vv, std::vector<int>& out) {
      vv = vars;
      size_t first_bound = 0;
      if (with_program) {
        for (const auto& t : f.program->trig) vv.push_back(t);
        first_bound = vv.size();
        for (const auto& [sym, e] : f.program->steps) vv.push_back(CodeVar{sym, CodeVar::bound, "", {}});
      }
      Dag dag(vv);
      out.clear();
      if (with_program) {
        for (size_t k = 0; k < f.program->steps.size(); ++k) dag.bind(static_cast<int>(first_bound + k), f.program->steps[k].second);
        const auto& Y = f.program->outputs;
        for (unsigned i = 0; i < Y.rows(); ++i)
          for (unsigned j = 0; j < Y.cols(); ++j) out.push_back(dag.add_output(Y(i, j), true));
      } else {
        for (const auto& e : exprs) out.push_back(dag.add_output(e, opt_.optimize));
      }
      return dag;
    };
    std::vector<CodeVar> vv;
    std::vector<int> out;
    Dag dag(vars);
    if (f.program && opt_.optimize) {
      dag = build(true, vv, out);
      // Factoring the expanded expressions can beat the program only when they are not much
      // longer than it; past that, skip the (slow) attempt.
      if (st.before.total() < 8 * dag.count(out).total()) {
        std::vector<CodeVar> vv2;
        std::vector<int> out2;
        Dag dag2 = build(false, vv2, out2);
        if (dag2.count(out2).total() < dag.count(out).total()) dag = std::move(dag2), out = out2, vv = vv2;
      }
    } else {
      dag = build(false, vv, out);
    }
    vars = vv;
    st.after = opt_.optimize ? dag.count(out) : st.before;

    const auto& nodes = dag.nodes();
    std::vector<int> uses(nodes.size(), 0);
    std::vector<char> alive(nodes.size(), 0);
    for (int o : out)
      if (o >= 0) alive[o] = 1, uses[o] += 2;  // outputs are referenced by name
    for (int id = static_cast<int>(nodes.size()) - 1; id >= 0; --id) {
      if (!alive[id]) continue;
      const auto& nd = nodes[id];
      if (nd.kind == Dag::Var || nd.kind == Dag::Const) continue;
      if (nd.a >= 0) alive[nd.a] = 1, ++uses[nd.a];
      if (nd.b >= 0) alive[nd.b] = 1, ++uses[nd.b];
    }
    std::vector<char> var_used(vars.size(), 0);
    for (size_t id = 0; id < nodes.size(); ++id)
      if (alive[id] && nodes[id].kind == Dag::Var) var_used[nodes[id].a] = 1;

    std::string code;
    std::vector<std::string> name(nodes.size());
    // Angles: each sum of parallel joint angles once, its sine and cosine once (sincos).
    if (opt_.optimize) {
      for (size_t v = 0; v < vars.size(); v += 1) {
        if (vars[v].kind != CodeVar::sine) continue;
        bool s = var_used[v], c = var_used[v + 1];
        if (!s && !c) continue;
        std::string idx = vars[v].c_name.substr(1);
        std::string arg = angle_text(vars[v]);
        if (vars[v].angle.size() > 1) {
          code += fmt::format("  const double q{} = {};\n", idx, arg);
          arg = "q" + idx;
        }
        if (s) code += fmt::format("  const double s{} = std::sin({});\n", idx, arg);
        if (c) code += fmt::format("  const double c{} = std::cos({});\n", idx, arg);
      }
    }
    auto var_text = [&](int v) -> std::string {
      const CodeVar& cv = vars[v];
      if (cv.kind == CodeVar::input || opt_.optimize) return cv.c_name;
      return fmt::format("std::{}({})", cv.kind == CodeVar::sine ? "sin" : "cos", angle_text(cv));
    };
    // prec: 3 atom, 2 product, 1 sum
    std::function<std::string(int, int, bool)> text = [&](int id, int prec, bool right_of_sub) -> std::string {
      const auto& nd = nodes[id];
      if (!name[id].empty()) return name[id];
      switch (nd.kind) {
        case Dag::Const: return c_double(nd.value);
        case Dag::Var: return var_text(nd.a);
        case Dag::Neg: return "-(" + text(nd.a, 0, false) + ")";
        case Dag::Mul: {
          std::string s = text(nd.a, 2, false) + " * " + text(nd.b, 3, false);
          return prec > 2 ? "(" + s + ")" : s;
        }
        case Dag::Add:
        case Dag::Sub: {
          std::string s = text(nd.a, 1, false) + (nd.kind == Dag::Add ? " + " : " - ") + text(nd.b, 1, nd.kind == Dag::Sub);
          return (prec > 1 || right_of_sub) ? "(" + s + ")" : s;
        }
      }
      return "";
    };
    int tmp = 0;
    for (size_t id = 0; id < nodes.size(); ++id) {
      if (!alive[id] || uses[id] < 2) continue;
      const auto& nd = nodes[id];
      if (nd.kind == Dag::Var || nd.kind == Dag::Const) continue;
      std::string t = text(static_cast<int>(id), 0, false);
      name[id] = fmt::format("t{}", tmp++);
      code += fmt::format("  const double {} = {};\n", name[id], t);
    }
    for (size_t k = 0; k < f.outputs.size(); ++k)
      code += fmt::format("  {} = {};\n", f.outputs[k].first, out[k] < 0 ? std::string("0.0") : text(out[k], 0, false));
    return code;
  }

 private:
  const Model& m_;
  const EmitOptions& opt_;
};

std::vector<std::pair<std::string, ex>> array_inputs(const std::string& c, const std::vector<GiNaC::realsymbol>& s) {
  std::vector<std::pair<std::string, ex>> r;
  for (size_t j = 0; j < s.size(); ++j) r.emplace_back(fmt::format("{}[{}]", c, j), s[j]);
  return r;
}

std::string ops_text(const OpCount& c) { return fmt::format("mul={} add={} calls={}", c.mul, c.add, c.calls); }

}  // namespace

std::string linear_combination_text(const Model& m, const matrix& P, int row) {
  std::string s;
  for (int j = 0; j < m.N(); ++j) {
    ex c = P(row, j);
    if (c.is_zero()) continue;
    std::string term;
    bool neg = false;
    if (GiNaC::is_a<GiNaC::numeric>(c)) {
      GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(c);
      neg = v.is_negative();
      if (neg) v = -v;
      term = v.is_equal(1) ? m.theta_names[j] : num_text(v) + "*" + m.theta_names[j];
    } else {
      term = "(" + num_text(c) + ")*" + m.theta_names[j];
    }
    if (s.empty()) s = neg ? "-" + term : term;
    else s += (neg ? " - " : " + ") + term;
  }
  return s.empty() ? "0" : s;
}

GeneratedCode emit_code(const Model& m, const Kinematics& k, const Dynamics& d, const BaseParameters& bp,
                        const EmitOptions& opt) {
  const int n = m.n, p = bp.p(), N = m.N();
  StraightLineProgram ne, ne_sl, ne_std;
  const bool have_ne = derive_regressor_newton_euler(m, d, bp, false, false, ne);
  const bool have_ne_sl = derive_regressor_newton_euler(m, d, bp, true, false, ne_sl);
  const bool have_ne_std = derive_regressor_newton_euler(m, d, bp, true, true, ne_std);
  const std::string r = m.name + opt.name_suffix;
  std::vector<GiNaC::realsymbol> pis, thetas;
  for (int i = 0; i < p; ++i) pis.emplace_back("pi_" + std::to_string(i + 1));
  std::vector<FunctionSpec> fns;

  auto q_in = array_inputs("q", m.q), qd_in = array_inputs("qd", m.qd), qdd_in = array_inputs("qdd", m.qdd);
  auto s_in = array_inputs("sigma", m.sigma), sd_in = array_inputs("sigmad", m.sigmad);
  // sign(qd_j), with sign(0) = 0, for Coulomb friction columns.
  std::vector<std::pair<std::string, ex>> sgn_in;
  for (int j = 0; j < n; ++j)
    sgn_in.emplace_back(fmt::format("(qd[{0}] > 0.0 ? 1.0 : (qd[{0}] < 0.0 ? -1.0 : 0.0))", j), m.sgn[j]);
  auto cat = [](std::initializer_list<std::vector<std::pair<std::string, ex>>> l) {
    std::vector<std::pair<std::string, ex>> r;
    for (const auto& v : l) r.insert(r.end(), v.begin(), v.end());
    return r;
  };
  auto mat_out = [](const std::string& nm, const matrix& M) {
    std::vector<std::pair<std::string, ex>> o;
    for (unsigned i = 0; i < M.rows(); ++i)
      for (unsigned j = 0; j < M.cols(); ++j) o.emplace_back(fmt::format("{}[{}]", nm, i * M.cols() + j), M(i, j));
    return o;
  };
  auto weighted = [&](const std::vector<matrix>& per_pi) {  // sum_k M_k pi_k, canonical
    matrix s(per_pi[0].rows(), per_pi[0].cols());
    for (int kk = 0; kk < p; ++kk) s = s.add(per_pi[kk].mul_scalar(pis[kk]));
    for (unsigned i = 0; i < s.rows(); ++i)
      for (unsigned j = 0; j < s.cols(); ++j) s(i, j) = s(i, j).expand();
    return s;
  };
  std::string Q = fmt::format("const double q[{}]", n), QD = fmt::format("const double qd[{}]", n);
  std::string SG = fmt::format("const double sigma[{}], const double sigmad[{}]", n, n);
  std::string PI = fmt::format("const double pi[{}]", p);

  fns.push_back({"regressor", fmt::format("{}, {}, {}, double Y[{}]", Q, QD, SG, n * p),
                 fmt::format("Y ({} x {}, row-major): B(q) sigmad + C(q, qd) sigma + g(q) = Y pi, the Slotine-Li\n"
                             "regressor with C from the Christoffel symbols. Columns: the base parameters pi below.\n"
                             "Units: SI (rad, m, s); Y pi in N m (revolute) or N (prismatic).", n, p),
                 cat({q_in, qd_in, s_in, sd_in, sgn_in}), mat_out("Y", bp.Y), have_ne_sl ? &ne_sl : nullptr});
  fns.push_back({"regressor_id", fmt::format("{}, {}, const double qdd[{}], double Y[{}]", Q, QD, n, n * p),
                 fmt::format("Y ({} x {}): the regressor at sigma = qd, sigmad = qdd: inverse dynamics\n"
                             "tau = B(q) qdd + C(q, qd) qd + g(q) = Y pi.", n, p),
                 cat({q_in, qd_in, qdd_in, sgn_in}), mat_out("Y", bp.Y_id), have_ne ? &ne : nullptr});
  fns.push_back({"regressor_std", fmt::format("{}, {}, {}, double Y[{}]", Q, QD, SG, n * N),
                 fmt::format("Y_std ({} x {}): as regressor, against the standard parameters theta below.", n, N),
                 cat({q_in, qd_in, s_in, sd_in, sgn_in}), mat_out("Y", d.Y_std), have_ne_std ? &ne_std : nullptr});
  {
    std::vector<GiNaC::realsymbol> th;
    for (int j = 0; j < N; ++j) th.emplace_back("theta_" + std::to_string(j));
    matrix pv(p, 1);
    for (int i = 0; i < p; ++i) {
      ex e = 0;
      for (int j = 0; j < N; ++j) e += bp.P(i, j) * th[j];
      pv(i, 0) = e;
    }
    fns.push_back({"base_parameters", fmt::format("const double theta[{}], double pi[{}]", N, p),
                   fmt::format("pi = P theta ({} base parameters from {} standard parameters).", p, N),
                   array_inputs("theta", th), mat_out("pi", pv)});
  }
  fns.push_back({"mass_matrix", fmt::format("{}, {}, double B[{}]", Q, PI, n * n),
                 fmt::format("B(q) ({} x {}, symmetric positive definite), from the base parameters.", n, n),
                 cat({q_in, array_inputs("pi", pis)}), mat_out("B", weighted(bp.B))});
  fns.push_back({"coriolis_matrix", fmt::format("{}, {}, {}, double C[{}]", Q, QD, PI, n * n),
                 fmt::format("C(q, qd) ({} x {}) from the Christoffel symbols: Bdot - 2C is skew-symmetric.", n, n),
                 cat({q_in, qd_in, array_inputs("pi", pis)}), mat_out("C", weighted(bp.C))});
  fns.push_back({"gravity", fmt::format("{}, {}, double g[{}]", Q, PI, n), fmt::format("g(q) ({}): gravity torques, dU/dq.", n),
                 cat({q_in, array_inputs("pi", pis)}), mat_out("g", weighted(bp.g))});
  fns.push_back({"position", fmt::format("{}, double x[3]", Q), "x(q) (3): origin of the last frame in frame 0 [m].", q_in,
                 mat_out("x", k.position)});
  fns.push_back({"jacobian", fmt::format("{}, double J[{}]", Q, 3 * n),
                 fmt::format("J(q) (3 x {}): position Jacobian of x, dx/dt = J qd.", n), q_in, mat_out("J", k.jacobian)});
  fns.push_back({"jacobian_dot_times", fmt::format("{}, {}, const double v[{}], double Jdv[3]", Q, QD, n),
                 "Jdot(q, qd) v (3): time derivative of the position Jacobian times v.", cat({q_in, qd_in, array_inputs("v", k.v)}),
                 mat_out("Jdv", k.jacobian_dot_times)});
  fns.push_back({"geometric_jacobian", fmt::format("{}, double J[{}]", Q, 6 * n),
                 fmt::format("J_g(q) (6 x {}): linear velocity of x (rows 0-2), angular velocity of the last link (rows 3-5).", n), q_in,
                 mat_out("J", k.geometric_jacobian)});
  bool complete = false;
  std::vector<ex> nominal = nominal_standard_parameters(m, &complete);
  {
    matrix nv(N, 1);
    for (int j = 0; j < N; ++j) nv(j, 0) = nominal[j];
    fns.push_back({"nominal_standard_parameters", fmt::format("double theta[{}]", N),
                   complete ? "theta (N): the nominal standard parameters of the robot file's inertial data."
                            : "theta (N): the nominal standard parameters of the robot file's inertial data\n"
                              "(INCOMPLETE: links or rotors without data give 0).",
                   {}, mat_out("theta", nv)});
  }

  Emitter em(m, opt);
  GeneratedCode gc;
  std::vector<std::string> bodies;
  for (const auto& f : fns) {
    FunctionStats st;
    bodies.push_back(em.body(f, st));
    gc.stats.push_back(st);
  }

  // ---- the header comment shared by all files ----
  std::string file_base = m.desc.file.substr(m.desc.file.find_last_of('/') + 1);
  std::string head;
  head += fmt::format("// Generated by dynreg {} from {} (sha256 {}).\n", DYNREG_VERSION, file_base, m.desc.file_sha256);
  head += fmt::format("// DO NOT EDIT: regenerate with `dynreg generate {} -o <dir>`{}.\n", file_base,
                      opt.optimize ? "" : " --naive");
  head += "//\n";
  head += fmt::format("// Robot '{}': n = {} joints ({} DH), {} standard parameters theta, {} base parameters pi.\n", m.name, n,
                      m.desc.convention == Convention::standard_dh ? "standard" : "modified", N, p);
  head += "// Joint variables q: rad (revolute) or m (prismatic). All arrays are row-major.\n";
  {
    bool fr = false;
    for (int j = 0; j < n; ++j) fr = fr || m.viscous_index[j] >= 0 || m.coulomb_index[j] >= 0;
    if (fr)
      head += "// Friction columns: fv<j> multiplies sigma_j (qd_j in regressor_id), fc<j> multiplies\n"
              "// sign(qd_j) with sign(0) = 0. Friction is in the regressors only, not in B, C, g.\n";
  }
  head += fmt::format("// Inertial reference point of link i: origin of frame {}, axes of frame i.\n",
                      m.desc.reference == InertialReference::own_frame ? "i" : "i-1");
  head += "//\n// Standard parameters theta (per link: m, first moments m*c, inertia tensor elements with\n"
          "// Ixy = -int xy dm, about the reference point; then rotor inertias I_m in joint order):\n";
  {
    std::string line = "//  ";
    for (int j = 0; j < N; ++j) {
      std::string item = fmt::format(" {}:{}", j, m.theta_names[j]);
      if (line.size() + item.size() > 98) head += line + "\n", line = "//  ";
      line += item;
    }
    head += line + "\n";
  }
  head += fmt::format("//\n// Base parameters pi = P theta ({}):\n", bp.declared ? "declared in the robot file, verified minimal" : "found automatically, exact");
  for (int i = 0; i < p; ++i) {
    head += fmt::format("//   {:>5} = {}\n", bp.names[i], linear_combination_text(m, bp.P, i));
    if (bp.declared) head += fmt::format("//           (declared as {})\n", m.desc.declared_base[i].text);
  }
  if (!bp.unidentifiable.empty()) {
    std::string s;
    for (int j : bp.unidentifiable) s += " " + m.theta_names[j];
    head += "// Standard parameters with no effect on the dynamics:" + s + "\n";
  }
  head += "//\n// Operation counts per call (mul, add = additions and subtractions, calls = sin/cos),\n"
          "// before optimization (expanded, nothing shared) and after (Horner, CSE, sincos once):\n";
  for (const auto& st : gc.stats)
    head += fmt::format("// ops {:<28} before {:<32} after {}\n", r + "_" + st.name, ops_text(st.before), ops_text(st.after));

  // ---- <robot>.h: the C ABI ----
  std::string guard = "DYNREG_GENERATED_" + r + "_H";
  for (auto& ch : guard) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  std::string h = head;
  h += fmt::format("#ifndef {0}\n#define {0}\n\n", guard);
  h += fmt::format("#define {}_DOF {}\n#define {}_NUM_BASE_PARAMS {}\n#define {}_NUM_STD_PARAMS {}\n\n", r, n, r, p, r, N);
  h += "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
  h += fmt::format("/* Names of the base parameters pi and of the standard parameters theta, in order. */\n");
  h += fmt::format("extern const char* const {}_base_parameter_names[{}];\n", r, p);
  h += fmt::format("extern const char* const {}_standard_parameter_names[{}];\n\n", r, N);
  for (size_t f = 0; f < fns.size(); ++f) {
    std::string doc;
    std::istringstream is(fns[f].doc);
    std::string line;
    while (std::getline(is, line)) doc += "/* " + line + " */\n";
    h += doc + fmt::format("void {}_{}({});\n\n", r, fns[f].name, fns[f].signature);
  }
  h += "#ifdef __cplusplus\n}  /* extern \"C\" */\n#endif\n\n#endif\n";

  // ---- <robot>.cpp ----
  std::string c = head;
  c += fmt::format("#include \"{}.h\"\n\n#include <cmath>\n\n", r);
  c += fmt::format("const char* const {}_base_parameter_names[{}] = {{", r, p);
  for (int i = 0; i < p; ++i) c += fmt::format("{}\"{}\"", i ? ", " : "", bp.names[i]);
  c += "};\n";
  c += fmt::format("const char* const {}_standard_parameter_names[{}] = {{", r, N);
  for (int j = 0; j < N; ++j) c += fmt::format("{}\"{}\"", j ? ", " : "", m.theta_names[j]);
  c += "};\n";
  for (size_t f = 0; f < fns.size(); ++f) {
    c += fmt::format("\n// {}\nvoid {}_{}({}) {{\n", gc.stats[f].name, r, fns[f].name, fns[f].signature);
    c += bodies[f];
    c += "}\n";
  }

  // ---- <robot>.hpp: thin Eigen layer ----
  std::string e = head;
  e += fmt::format("#pragma once\n\n#include \"{}.h\"\n\n#include <Eigen/Core>\n\nnamespace dynreg::generated::{} {{\n\n", r, r);
  e += fmt::format("constexpr int dof = {}, num_base = {}, num_std = {};\n", n, p, N);
  e += "// Row-major like the C ABI (Eigen forbids row-major storage for a single column).\n";
  e += "template <int R, int C>\nusing Mat = Eigen::Matrix<double, R, C, (C == 1 && R != 1) ? Eigen::ColMajor : Eigen::RowMajor>;\n";
  e += "using Joints = Eigen::Matrix<double, dof, 1>;\nusing Base = Eigen::Matrix<double, num_base, 1>;\n"
       "using Standard = Eigen::Matrix<double, num_std, 1>;\nusing Point = Eigen::Matrix<double, 3, 1>;\n\n";
  e += fmt::format(
      "inline Mat<dof, num_base> regressor(const Joints& q, const Joints& qd, const Joints& sigma, const Joints& sigmad) {{\n"
      "  Mat<dof, num_base> Y;\n  {0}_regressor(q.data(), qd.data(), sigma.data(), sigmad.data(), Y.data());\n  return Y;\n}}\n"
      "inline Mat<dof, num_base> regressor_id(const Joints& q, const Joints& qd, const Joints& qdd) {{\n"
      "  Mat<dof, num_base> Y;\n  {0}_regressor_id(q.data(), qd.data(), qdd.data(), Y.data());\n  return Y;\n}}\n"
      "inline Mat<dof, num_std> regressor_std(const Joints& q, const Joints& qd, const Joints& sigma, const Joints& sigmad) {{\n"
      "  Mat<dof, num_std> Y;\n  {0}_regressor_std(q.data(), qd.data(), sigma.data(), sigmad.data(), Y.data());\n  return Y;\n}}\n"
      "inline Base base_parameters(const Standard& theta) {{\n  Base pi;\n  {0}_base_parameters(theta.data(), pi.data());\n  return pi;\n}}\n"
      "inline Mat<dof, dof> mass_matrix(const Joints& q, const Base& pi) {{\n"
      "  Mat<dof, dof> B;\n  {0}_mass_matrix(q.data(), pi.data(), B.data());\n  return B;\n}}\n"
      "inline Mat<dof, dof> coriolis_matrix(const Joints& q, const Joints& qd, const Base& pi) {{\n"
      "  Mat<dof, dof> C;\n  {0}_coriolis_matrix(q.data(), qd.data(), pi.data(), C.data());\n  return C;\n}}\n"
      "inline Joints gravity(const Joints& q, const Base& pi) {{\n  Joints g;\n  {0}_gravity(q.data(), pi.data(), g.data());\n  return g;\n}}\n"
      "inline Point position(const Joints& q) {{\n  Point x;\n  {0}_position(q.data(), x.data());\n  return x;\n}}\n"
      "inline Mat<3, dof> jacobian(const Joints& q) {{\n  Mat<3, dof> J;\n  {0}_jacobian(q.data(), J.data());\n  return J;\n}}\n"
      "inline Point jacobian_dot_times(const Joints& q, const Joints& qd, const Joints& v) {{\n"
      "  Point r;\n  {0}_jacobian_dot_times(q.data(), qd.data(), v.data(), r.data());\n  return r;\n}}\n"
      "inline Mat<6, dof> geometric_jacobian(const Joints& q) {{\n  Mat<6, dof> J;\n  {0}_geometric_jacobian(q.data(), J.data());\n  return J;\n}}\n"
      "inline Standard nominal_standard_parameters() {{\n  Standard t;\n  {0}_nominal_standard_parameters(t.data());\n  return t;\n}}\n",
      r);
  e += fmt::format("\n}}  // namespace dynreg::generated::{}\n", r);

  gc.files = {{r + ".h", h}, {r + ".cpp", c}, {r + ".hpp", e}};
  return gc;
}

// One transaction: every file is first written to a temporary in dir; then each existing target
// is backed up (hard link, or a copy where links are not supported) and the temporaries are
// renamed over the targets. If any step fails, the targets already replaced are restored from
// their backups (or removed if they did not exist before), temporaries and backups are deleted and
// a directory created for the run is removed again, so the directory is exactly as before. Only
// a crash inside the rename loop can leave a mix; the old files are then in .<name>.bak<pid>.
void write_files(const std::string& dir, const std::vector<GeneratedFile>& files) {
  struct stat st {};
  std::vector<std::string> created;  // directories this call made (like mkdir -p), outermost first
  if (stat(dir.c_str(), &st) != 0) {
    std::vector<std::string> missing;
    for (std::string d = dir; !d.empty() && d != "/" && d != "." && stat(d.c_str(), &st) != 0 && errno == ENOENT;) {
      missing.push_back(d);
      size_t slash = d.find_last_of('/');
      d = slash == std::string::npos ? "" : d.substr(0, slash);
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      if (mkdir(it->c_str(), 0777) != 0) {
        int err = errno;
        for (auto c = created.rbegin(); c != created.rend(); ++c) rmdir(c->c_str());
        throw std::runtime_error(dir + ": cannot create output directory: " + std::strerror(err));
      }
      created.push_back(*it);
    }
    if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      throw std::runtime_error(dir + ": cannot create output directory: " + std::strerror(errno));
  } else if (!S_ISDIR(st.st_mode)) {
    throw std::runtime_error(dir + ": output path exists and is not a directory");
  }
  struct Entry {
    std::string dst, tmp, bak;
    bool tmp_live = false, bak_live = false, replaced = false;
  };
  const std::string tag = std::to_string(getpid());
  std::vector<Entry> es;
  for (const auto& f : files) es.push_back({dir + "/" + f.name, dir + "/." + f.name + ".tmp" + tag, dir + "/." + f.name + ".bak" + tag});
  // Undoes everything; returns what could not be undone ("" if nothing).
  auto rollback = [&]() -> std::string {
    std::string left;
    for (auto it = es.rbegin(); it != es.rend(); ++it) {
      Entry& e = *it;
      if (e.replaced) {
        if (e.bak_live) {
          if (std::rename(e.bak.c_str(), e.dst.c_str()) == 0) e.bak_live = false;
          else left += " " + e.bak;
        } else {
          std::remove(e.dst.c_str());
        }
      }
      if (e.tmp_live) std::remove(e.tmp.c_str());
      if (e.bak_live && !e.replaced) std::remove(e.bak.c_str());
    }
    for (auto c = created.rbegin(); c != created.rend(); ++c) rmdir(c->c_str());
    return left;
  };
  auto fail = [&](const std::string& what) {
    std::string msg = what + (errno ? std::string(": ") + std::strerror(errno) : std::string());
    std::string left = rollback();
    throw std::runtime_error(msg + (left.empty() ? " (output directory left unchanged)"
                                                 : "; could not restore the previous files, they are kept as" + left));
  };
  // 1. Temporaries.
  for (size_t i = 0; i < files.size(); ++i) {
    errno = 0;
    std::ofstream out(es[i].tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail(dir + ": cannot write into output directory");
    es[i].tmp_live = true;
    out << files[i].content;
    out.close();
    if (!out) fail(es[i].tmp + ": write failed");
  }
  // 2. Backups of the files about to be replaced (a directory in the way cannot be backed up:
  // the rename below fails on it and everything is undone).
  for (auto& e : es) {
    struct stat ds {};
    if (lstat(e.dst.c_str(), &ds) != 0 || S_ISDIR(ds.st_mode)) continue;
    std::remove(e.bak.c_str());
    if (link(e.dst.c_str(), e.bak.c_str()) != 0) {
      errno = 0;
      std::ifstream in(e.dst, std::ios::binary);
      std::ofstream out(e.bak, std::ios::binary | std::ios::trunc);
      if (!in || !out) fail(e.dst + ": cannot back up the previous file");
      e.bak_live = true;
      out << in.rdbuf();
      out.close();
      if (!out) fail(e.dst + ": cannot back up the previous file");
    }
    e.bak_live = true;
  }
  // 3. Into place.
  for (auto& e : es) {
    errno = 0;
    if (std::rename(e.tmp.c_str(), e.dst.c_str()) != 0) fail(e.dst + ": cannot rename into place");
    e.tmp_live = false;
    e.replaced = true;
  }
  for (auto& e : es)
    if (e.bak_live) std::remove(e.bak.c_str());
}

}  // namespace dynreg::gen
