// Each stage of the generator on its own, on inputs small enough to check by hand.
#include <catch2/catch.hpp>

#include "pipeline.hpp"
#include "reduce_modular.hpp"

#include <algorithm>
#include <cmath>

using namespace dynreg::gen;
using GiNaC::ex;

namespace {
const char* two_link =
    "name: two\ngravity: [0, 0, -9.81]\njoints:\n"
    "  - {type: revolute, a: 0.5, alpha: pi/2, d: 0.1, theta: 0}\n"
    "  - {type: revolute, a: 0.25, alpha: 0, d: 0, theta: pi/6}\n";
}  // namespace

TEST_CASE("model: a standard-DH joint transform is Rz(q + theta) Tz(d) Tx(a) Rx(alpha)", "[generator][stages]") {
  Model m = build_model(parse_robot_text(two_link, "two.yaml"));
  const double q = 0.7, th = 3.14159265358979323846 / 6;  // joint 2: theta offset pi/6, alpha 0
  GiNaC::exmap at{{m.s[1], std::sin(q)}, {m.c[1], std::cos(q)}};
  const JointTransform& J = m.joints[1];
  const double c = std::cos(q + th), s = std::sin(q + th);
  const double R[9] = {c, -s, 0, s, c, 0, 0, 0, 1}, p[3] = {0.25 * c, 0.25 * s, 0};
  for (int k = 0; k < 9; ++k) CHECK(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(J.R[k].subs(at))).to_double() == Approx(R[k]).margin(1e-15));
  for (int k = 0; k < 3; ++k) CHECK(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(J.p[k].subs(at))).to_double() == Approx(p[k]).margin(1e-15));
  CHECK(J.axis_at == AxisAt::parent_origin);
}

TEST_CASE("program: trivial steps stay inline, identities vanish inside a step, exact evaluation", "[generator][stages]") {
  Model m = build_model(parse_robot_text(two_link, "two.yaml"));
  ProgramBuilder P([&](const ex& e) { return m.canon(e); });
  P.block("one block");
  ex a = P.let(3 * m.qd[0], "a");                                          // a scaled symbol: inline
  ex b = P.let(m.s[0] * m.s[0] + m.c[0] * m.c[0], "b");                    // = 1: inline
  ex c = P.let(m.qd[0] * m.qd[1] + m.s[0], "c");                           // a real step
  P.output("y[0]", a * b + c * c, "the output");
  Program p = P.take();
  CHECK(a.is_equal(3 * m.qd[0]));
  CHECK(b.is_equal(1));
  REQUIRE(p.steps.size() == 1);
  CHECK(p.steps[0].name == "c");
  ExactValues v{{m.qd[0], GiNaC::numeric(2)}, {m.qd[1], GiNaC::numeric(1, 3)}, {m.s[0], GiNaC::numeric(3, 5)}};
  const ex y = evaluate_exactly(p, v)[0];
  // 3*2 + (2/3 + 3/5)^2 = 6 + 361/225
  CHECK(y.is_equal(GiNaC::numeric(6) + GiNaC::numeric(361, 225)));
}

TEST_CASE("optimize: Horner and shared subexpressions, counted", "[generator][stages]") {
  GiNaC::realsymbol x("x"), y("y"), z("z");
  std::vector<CodeVar> in{{x, CodeVar::input, "x", {}}, {y, CodeVar::input, "y", {}}, {z, CodeVar::input, "z", {}}};
  Program p;
  p.outputs = {{"o[0]", x * y + x * z, ""}, {"o[1]", 2 * (y + z), ""}};
  OptimizedProgram o = optimize_program(p, in, Factoring::horner);
  // x*(y + z) and 2*(y + z) share y + z: 2 multiplications, 1 addition.
  CHECK(o.after.mul == 2);
  CHECK(o.after.add == 1);
  CHECK(o.before.mul == 4);  // as derived, expanded, nothing shared: x*y, x*z, 2*y, 2*z
}

TEST_CASE("reduce: the modular decision finds an exact dependency between columns", "[generator][stages]") {
  Model m = build_model(parse_robot_text(two_link, "two.yaml"));
  // A 'regressor' with N columns over the model's inputs: column 1 = 3/7 column 0 + column 2,
  // column 3 zero, the others independent monomials.
  Program p;
  const int n = m.n, N = m.N();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < N; ++j) {
      ex e = 0;
      const ex base = m.s[i] * m.qd[0] + j * m.c[1] * m.qdd[i] + GiNaC::pow(m.qd[1], j % 4 + 1) * (i + 1);
      if (j == 0) e = m.s[0] * m.qd[i];
      else if (j == 1) e = GiNaC::numeric(3, 7) * m.s[0] * m.qd[i] + m.c[0] * m.qdd[1];
      else if (j == 2) e = m.c[0] * m.qdd[1];
      else if (j == 3) e = 0;
      else e = base * GiNaC::pow(m.qdd[0], j);
      p.outputs.push_back(Output{"Y", e.expand(), ""});
    }
  std::vector<int> order(N);
  for (int j = 0; j < N; ++j) order[j] = j;
  auto d = modular_dependencies(m, p, order);
  REQUIRE(d);
  CHECK(std::find(d->zero_columns.begin(), d->zero_columns.end(), 3) != d->zero_columns.end());
  CHECK(d->independent.size() >= 2);
  CHECK(d->independent[0] == 0);
  CHECK(d->independent[1] == 1);
  CHECK(std::find(d->independent.begin(), d->independent.end(), 2) == d->independent.end());
  // Column 2 is processed after column 1: column 2 = column 1 - 3/7 column 0.
  REQUIRE(d->beta[2].size() == 2);
  CHECK(d->beta[2][0].is_equal(GiNaC::numeric(-3, 7)));
  CHECK(d->beta[2][1].is_equal(1));
}

TEST_CASE("emit: blocks, per-quantity names and stores that say which entry they are", "[generator][stages]") {
  PipelineResult r = run_pipeline(std::string(DYNREG_SOURCE_DIR) + "/robots/smart3.yaml", EmitOptions{});
  const std::string& cpp = r.code.files[1].content;
  CHECK(r.code.files[1].name == "smart3.cpp");
  CHECK(cpp.find("  // link 3, backward pass\n") != std::string::npos);
  CHECK(cpp.find("const double N3_z = ") != std::string::npos);      // moment on link 3, about o_3
  CHECK(cpp.find("tau[1] = ") != std::string::npos);
  CHECK(cpp.find(";  // row 2, pi7\n") != std::string::npos);
  CHECK(cpp.find("constexpr double a2 = 0.7;") != std::string::npos);  // constants named once
  CHECK(cpp.find("(s2 * s2 + c2 * c2)") == std::string::npos);
}
