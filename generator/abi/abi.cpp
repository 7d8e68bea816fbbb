// The C ABI table: names, parameters, documentation and programs of every generated function.
#include "abi.hpp"

#include <fmt/format.h>

namespace dynreg::gen {

using GiNaC::ex;

std::string AbiFunction::signature() const {
  std::string s;
  for (const auto& p : params) {
    s += s.empty() ? "" : ", ";
    s += p.size() == 0 ? fmt::format("double {}", p.name)
                       : fmt::format("{}double {}[{}]", p.direction == AbiParam::in ? "const " : "", p.name, p.size());
  }
  return s;
}

namespace {

template <class S>
std::vector<CodeVar> array_vars(const std::string& c, const std::vector<S>& s) {
  std::vector<CodeVar> r;
  for (size_t j = 0; j < s.size(); ++j) r.push_back(CodeVar{s[j], CodeVar::input, fmt::format("{}[{}]", c, j), {}});
  return r;
}

std::vector<CodeVar> cat(std::initializer_list<std::vector<CodeVar>> l) {
  std::vector<CodeVar> r;
  for (const auto& v : l) r.insert(r.end(), v.begin(), v.end());
  return r;
}

// sin/cos of every revolute joint, computed once per call into JointTrig tr (all angles at once)
// and read from there by every function and helper.
std::vector<CodeVar> joint_trig(const Model& m) {
  const std::string holder = "tr";
  std::vector<CodeVar> trig;
  for (int j = 0; j < m.n; ++j) {
    if (!m.revolute(j)) continue;
    std::vector<std::pair<int, std::string>> ang{{1, fmt::format("q[{}]", j)}};
    trig.push_back(CodeVar{m.s[j], CodeVar::sine, fmt::format("s{}", j + 1), ang, -1, false, holder});
    trig.push_back(CodeVar{m.c[j], CodeVar::cosine, fmt::format("c{}", j + 1), ang, -1, false, holder});
  }
  return trig;
}

// The robot's value of a size of the table.
struct Sizes {
  int n, p, N, m;
  int operator()(abi::Dim d) const {
    switch (d) {
      case abi::Dim::one: return 1;
      case abi::Dim::n: return n;
      case abi::Dim::p: return p;
      case abi::Dim::N: return N;
      case abi::Dim::m: return m;
      case abi::Dim::three: return 3;
      case abi::Dim::six: return 6;
    }
    return 0;
  }
};

// The argument's type in the Eigen layer (<robot>.hpp): the named vectors, else Mat<rows, cols>
// with the robot's constants.
std::string eigen_type(const abi::Arg& a, const Sizes& z) {
  using abi::Dim;
  if (a.kind == abi::Arg::scalar) return "double";
  auto c = [&](Dim d) {
    return d == Dim::n ? std::string("dof") : d == Dim::p ? "num_base" : d == Dim::N ? "num_std" : std::to_string(z(d));
  };
  if (a.cols == Dim::one) {
    switch (a.rows) {
      case Dim::n: return "Joints";
      case Dim::p: return "Base";
      case Dim::N: return "Standard";
      case Dim::three: return "Point";
      default: return fmt::format("Eigen::Matrix<double, {}, 1>", z(a.rows));
    }
  }
  return fmt::format("Mat<{}, {}>", c(a.rows), c(a.cols));
}

// "the position x of the last frame's origin" or "... the angular velocity": the rows of Y_x.
std::string task_rows(int k) {
  return k == 3 ? "the position x of the last frame's origin (m = 3)"
                : "the linear velocity of x, then the angular velocity of the last link (m = 6,\n"
                  "geometric Jacobian)";
}

// One function of the table at the robot's sizes, with its program: the inputs are the array
// arguments' symbols in order, then a status check's reciprocal, sign(qd) where it takes qd (for
// Coulomb friction; an input the program does not read costs nothing: the optimizer's DAG holds
// only what the outputs use), and the joints' sines and cosines where it takes q.
AbiFunction robot_function(const abi::Function& e, const Model& m, const BasePrograms& b, const Sizes& z,
                           const std::vector<CodeVar>& trig, const std::vector<CodeVar>& sgn) {
  AbiFunction f;
  f.entry = &e;
  f.name = e.name;
  if (e.availability == abi::Availability::square_task_jacobian && b.task.m == 0) {
    f.absent = b.task.absent;
    return f;
  }
  const bool own_program = e.body == abi::Body::program;  // else the emitter composes it
  if (own_program) f.program = b.program(e.name);
  bool takes_q = false, takes_qd = false;
  for (const abi::Arg& a : e.args) {
    const bool scalar = a.kind == abi::Arg::scalar;
    f.params.push_back(AbiParam{a.name, eigen_type(a, z), a.kind == abi::Arg::out ? AbiParam::out : AbiParam::in,
                                scalar ? 0 : z(a.rows), scalar ? 0 : z(a.cols)});
    const int size = f.params.back().size();
    if (a.kind != abi::Arg::in || !own_program) continue;
    const auto& symbols = b.arguments.at(a.name);
    f.inputs = cat({f.inputs, array_vars(a.name, std::vector<GiNaC::realsymbol>(symbols.begin(), symbols.begin() + size))});
    takes_q = takes_q || a.name == std::string("q");
    takes_qd = takes_qd || a.name == std::string("qd");
  }
  if (e.status) {
    f.guard = AbiGuard{e.status->step, e.status->threshold, e.status->reciprocal};
    f.inputs.push_back(CodeVar{b.arguments.at(e.status->reciprocal).at(0), CodeVar::input, e.status->reciprocal, {}});
  }
  if (takes_qd) f.inputs = cat({f.inputs, sgn});
  if (takes_q) f.inputs = cat({f.inputs, trig});
  f.body = e.body;
  f.doc = fmt::format(fmt::runtime(e.header_doc), fmt::arg("n", z.n), fmt::arg("p", z.p), fmt::arg("N", z.N), fmt::arg("m", z.m),
                      fmt::arg("task_rows", z.m ? task_rows(z.m) : ""),
                      fmt::arg("incomplete", b.nominal_complete ? "" : "\n(INCOMPLETE: links or rotors without data give 0)"));
  return f;
}

}  // namespace

std::vector<AbiHelper> abi_helpers(const Model& m, const BasePrograms& b) {
  const int n = m.n;
  const auto tr = joint_trig(m);
  // A helper takes the joint arrays its part reads, in this order (q only where a prismatic
  // joint makes it a length; revolute joints enter through tr).
  const std::pair<const char*, const std::vector<GiNaC::realsymbol>*> arrays[] = {
      {"q", &m.q}, {"qd", &m.qd}, {"qdd", &m.qdd}, {"sigma", &m.sigma}, {"sigmad", &m.sigmad}};
  std::vector<AbiHelper> h;
  for (const SharedPart& part : b.parts) {
    AbiHelper helper{part, {}, {}};
    for (const auto& [name, symbols] : arrays) {
      bool read = false;
      for (const Step& st : part.program.steps)
        for (const auto& sym : *symbols) read = read || st.value.has(sym);
      if (!read) continue;
      helper.params.push_back(AbiParam{name, "Joints", AbiParam::in, n, 1});
      const auto vars = array_vars(name, *symbols);
      helper.inputs.insert(helper.inputs.end(), vars.begin(), vars.end());
    }
    helper.inputs.insert(helper.inputs.end(), tr.begin(), tr.end());
    h.push_back(std::move(helper));
  }
  return h;
}

std::vector<AbiFunction> abi_functions(const Model& m, const BasePrograms& b) {
  const int n = m.n;
  const Sizes z{n, static_cast<int>(b.arguments.at("pi").size()), m.N(), b.task.m};
  const std::vector<CodeVar> trig = joint_trig(m);
  std::vector<CodeVar> sgn;  // sign(qd_j), with sign(0) = 0, for Coulomb friction columns
  for (int j = 0; j < n; ++j)
    sgn.push_back(CodeVar{m.sgn[j], CodeVar::input, fmt::format("(qd[{0}] > 0.0 ? 1.0 : (qd[{0}] < 0.0 ? -1.0 : 0.0))", j), {}});
  std::vector<AbiFunction> f;
  for (const abi::Function& e : abi::abi_table()) f.push_back(robot_function(e, m, b, z, trig, sgn));
  return f;
}

}  // namespace dynreg::gen
