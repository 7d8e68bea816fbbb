// Each stage of the generator on its own, on inputs small enough to check by hand.
#include <catch2/catch.hpp>

#include "pipeline.hpp"
#include "reduce_modular.hpp"
#include "write.hpp"

#include <algorithm>
#include <filesystem>
#include <unistd.h>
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

TEST_CASE("program: a shared part opens every program that includes it, under its own names", "[generator][stages]") {
  Model m = build_model(parse_robot_text(two_link, "two.yaml"));
  auto canon = [&](const ex& e) { return m.canon(e); };
  ProgramBuilder S(canon);
  S.block("the part");
  const ex w = S.let(m.qd[0] * m.s[1] + m.qd[1], "w");
  const SharedPart part{"pass", "ps", "a pass", S.take()};
  ProgramBuilder A(canon), B(canon);
  A.include(part);
  B.include(part);
  const ex a = A.let(w * m.c[1] + m.qd[0], "w");  // the part already has a "w"
  A.output("y[0]", a * w, "");
  B.output("y[0]", w + m.qd[1], "");
  const Program pa = A.take(), pb = B.take();
  REQUIRE(pa.steps.size() == 2);
  CHECK(ex(pa.steps[0].symbol).is_equal(w));  // the same symbol in every program that includes it
  CHECK(ex(pb.steps[0].symbol).is_equal(w));
  CHECK(pa.steps[0].part == "ps");
  CHECK(pa.steps[1].part.empty());
  CHECK(pa.steps[1].name == "w_2");
  CHECK(pa.blocks[pa.steps[0].block] == "the part");
  // Each program still evaluates on its own.
  ExactValues v{{m.qd[0], GiNaC::numeric(2)}, {m.qd[1], GiNaC::numeric(1, 3)}, {m.s[1], GiNaC::numeric(3, 5)}, {m.c[1], GiNaC::numeric(4, 5)}};
  const GiNaC::numeric wv = GiNaC::numeric(2) * GiNaC::numeric(3, 5) + GiNaC::numeric(1, 3);
  CHECK(evaluate_exactly(pb, v)[0].is_equal(wv + GiNaC::numeric(1, 3)));
  CHECK(evaluate_exactly(pa, v)[0].is_equal((wv * GiNaC::numeric(4, 5) + 2) * wv));
}

TEST_CASE("optimize: a function imports a shared part's DAG and shares its subexpressions", "[generator][stages]") {
  GiNaC::realsymbol x("x"), y("y"), z("z"), s("s");
  const std::vector<CodeVar> in{{x, CodeVar::input, "x", {}}, {y, CodeVar::input, "y", {}}, {z, CodeVar::input, "z", {}}};
  SharedPart part{"pass", "ps", "", {}};
  part.program.steps.push_back(Step{s, -x * y + z, "s", 0, ""});
  part.program.blocks = {""};
  const OptimizedProgram po = optimize_part(part, in);
  REQUIRE(po.outputs.size() == 1);
  Program f;
  f.blocks = {""};
  f.steps.push_back(Step{s, -x * y + z, "s", 0, "ps"});
  f.outputs = {{"o[0]", s * z, ""}, {"o[1]", 3 * x * y, ""}};
  const OptimizedProgram fo = optimize_program(f, in, Factoring::horner, {po}, {"ps"});
  // o[0] = s z with s imported; o[1] = 3 (x y) shares the part's x y.
  const Dag::Node& o0 = fo.dag.nodes()[fo.outputs[0]];
  CHECK(o0.kind == Dag::Mul);
  CHECK((fo.node_part[o0.a] == 0 || fo.node_part[o0.b] == 0));
  const Dag::Node& o1 = fo.dag.nodes()[fo.outputs[1]];
  REQUIRE(o1.kind == Dag::Mul);
  CHECK((fo.node_part[o1.a] == 0 || fo.node_part[o1.b] == 0));  // x*y: the part's node
  // x*y, z - (x y) [the part], (s) z, 3 (x y): three products, one subtraction, each once.
  CHECK(fo.after.mul == 3);
  CHECK(fo.after.add == 1);
}

TEST_CASE("emit: each forward pass is printed once, as a helper the functions of its rates call", "[generator][stages]") {
  PipelineResult r = run_pipeline(std::string(DYNREG_SOURCE_DIR) + "/robots/puma560.yaml", EmitOptions{});
  const std::string& cpp = r.code.files[1].content;
  auto count = [&](const std::string& s) {
    size_t k = 0;
    for (size_t at = cpp.find(s); at != std::string::npos; at = cpp.find(s, at + 1)) ++k;
    return k;
  };
  CHECK(count("  sl.dw3_x = ") == 1);
  CHECK(count("  id.dw3_x = ") == 1);
  CHECK(count("const double dw3_x = ") == 2);  // task_regressor (rates J^-1 r) and nonlinear_effects (qdd = 0)
  CHECK(count("  slotine_li_pass(tr, qd, sigma, sigmad, sl);\n") == 4);  // regressor, _std, _times, _transpose_times
  CHECK(count("  inverse_dynamics_pass(tr, qd, qdd, id);\n") == 4);     // regressor_id, _tangent, inverse_dynamics, _derivatives
  CHECK(count("  unit_motions(tr, um);\n") == 4);                       // the three regressors, the tangent
  CHECK(count("  joint_trig(q, tr);\n") == 19);                       // every function of q (not base_parameters ...)
  CHECK(count("sincos_angles(") == 3);                                  // defined, in joint_trig, in puma560_sincos
}

TEST_CASE("write: a missing directory is made, however its name ends (out/, a//b/)", "[generator][stages]") {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("dynreg_write_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  for (const std::string rel : {"out/", "a//b/", "c/d", "e//"}) {
    const std::string dir = (root / rel).string();
    CAPTURE(dir);
    REQUIRE_NOTHROW(write_files(dir, {{"x.h", "x\n"}, {"x.cpp", "y\n"}}));
    CHECK(fs::is_directory(dir));
    CHECK(fs::exists(fs::path(dir) / "x.h"));
    CHECK(fs::exists(fs::path(dir) / "x.cpp"));
    REQUIRE_NOTHROW(write_files(dir, {{"x.h", "z\n"}}));  // existing now: replaced in place
  }
  // A path through a file is refused and leaves nothing behind.
  write_files((root / "f").string(), {{"plain", "p\n"}});
  CHECK_THROWS_WITH(write_files((root / "f" / "plain" / "g/").string(), {{"x.h", "x\n"}}),
                    Catch::Matchers::Contains("cannot create output directory"));
  fs::remove_all(root);
}
