// dynreg_bench: how fast the generated regressors are, against the alternatives, measured in one
// run on one machine (Google Benchmark), followed by two tables:
//   1. ns per call of every variant and its ratio to the optimized generated code of the same
//      benchmark group (same run);
//   2. the operation counts of every generated function before and after optimization, read
//      from the generated headers (the generator's own "// ops" lines).
//
// Variants of the regressor evaluation (random states prepared before the timed loop, outputs
// kept alive with DoNotOptimize):
//   generated      dynreg's default output (generated/<robot>/, Horner + CSE + sincos once)
//   naive          the same expressions printed expanded, without CSE, sin/cos inline
//                  (`dynreg generate --naive --suffix _naive`, built from the robot file at build
//                  time). GCC merges its repeated sin/cos calls by itself;
//   naive_calls    the same, compiled with -fno-builtin-sin/cos so that every sin/cos is called
//                  as printed (the cost of not sharing the trigonometric functions)
//   ginac          GiNaC substituting the state into the symbolic regressor and evaluating it,
//                  the interpreted baseline (pipeline run at start-up)
//   paper          the paper's hand-written SMART-3 regressor (runtime/paper)
//   numeric_rnea   a recursive Newton-Euler standard-parameter regressor (bench/numeric_rnea.hpp)
//   kdl_rne        Orocos KDL's ChainIdSolver_RNE (tau only)
// Before timing, every variant is checked against the generated code on the same states.
//
// Extra options (before the Google Benchmark ones):
//   --dump-geometry ROBOT.yaml   print the robot's numeric DH geometry (for bench/callgrind.sh)
//   --source-dir DIR             where robots/ and generated/ are (default: the configured tree)
//   --tables-out FILE            also write the two tables (Markdown) to FILE
//   --no-ginac                   skip the (slow) GiNaC baseline
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <kdl/jntarray.hpp>

#include "casestudy_bench.hpp"
#include "geometry_io.hpp"
#include "kdl_chain.hpp"
#include "numeric_rnea.hpp"
#include "op_counts.hpp"
#include "paper/smart3_paper.hpp"
#include "pipeline.hpp"
#include "puma560/puma560.h"
#ifdef DYNREG_BENCH_PUMA560_NAIVE  // bench/CMakeLists.txt: only where asked for (minutes to compile)
#include "puma560_naive/puma560_naive.h"
#include "puma560_naive_calls/puma560_naive_calls.h"
#endif
#include "smart3/smart3.h"
#include "smart3_naive/smart3_naive.h"
#include "smart3_naive_calls/smart3_naive_calls.h"
#include "control/task_space.hpp"

#ifndef DYNREG_SOURCE_DIR
#define DYNREG_SOURCE_DIR "."
#endif
#ifndef DYNREG_BENCH_ROBOTS
#define DYNREG_BENCH_ROBOTS "smart3,puma560"
#endif
#ifndef DYNREG_BENCH_FLAGS
#define DYNREG_BENCH_FLAGS ""
#endif

namespace gen = dynreg::gen;
using dynreg::bench::NumericRobot;

namespace {

// ------------------------------------------------------------------------------------------------
// Inputs.

struct State {
  double q[dynreg::bench::kMaxDof], qd[dynreg::bench::kMaxDof], qdd[dynreg::bench::kMaxDof];
  double sigma[dynreg::bench::kMaxDof], sigmad[dynreg::bench::kMaxDof];
};
constexpr size_t kStates = 256;

std::vector<State> random_states(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53); };
  std::vector<State> s(kStates);
  for (State& x : s) {
    std::memset(&x, 0, sizeof x);
    for (int i = 0; i < n; ++i) {
      x.q[i] = u(-M_PI, M_PI);
      x.qd[i] = u(-2, 2);
      x.qdd[i] = u(-5, 5);
      x.sigma[i] = u(-2, 2);
      x.sigmad[i] = u(-5, 5);
    }
  }
  return s;
}

double to_double(const GiNaC::ex& e) {
  const GiNaC::ex v = GiNaC::evalf(e);
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::runtime_error("not a number in the robot file");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

NumericRobot numeric_robot(const gen::RobotDescription& d) {
  NumericRobot r;
  r.n = static_cast<int>(d.joints.size());
  if (r.n > dynreg::bench::kMaxDof) throw std::runtime_error("too many joints");
  r.previous_frame = d.reference == gen::InertialReference::previous_frame;
  for (int k = 0; k < 3; ++k) r.gravity[k] = to_double(d.gravity[k]);
  if (d.convention != gen::Convention::standard_dh) throw std::runtime_error(d.file + ": bench needs standard DH");
  for (int i = 0; i < r.n; ++i) {
    const gen::JointDesc& j = d.joints[i];
    if (j.viscous || j.coulomb) throw std::runtime_error(d.file + ": bench's numeric regressor has no friction");
    auto& o = r.joints[i];
    o.prismatic = j.type == gen::JointType::prismatic;
    o.a = to_double(j.a);
    o.alpha = to_double(j.alpha);
    o.d = to_double(j.d);
    o.theta = to_double(j.theta);
    o.rotor = j.rotor.has_value();
    if (o.rotor) o.gear_ratio = to_double(j.rotor->gear_ratio);
  }
  r.prepare();
  return r;
}

std::string source_dir = DYNREG_SOURCE_DIR;
std::string robot_file(const std::string& name) { return source_dir + "/robots/" + name + ".yaml"; }

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

// ------------------------------------------------------------------------------------------------
// The GiNaC baseline: substitute the numbers into the symbolic regressor and evaluate.

class GinacRegressor {
 public:
  // Evaluates the generated function `name`'s program (the regressor of the base parameters) by
  // substituting the numbers step by step, as a symbolic tool evaluating at run time would.
  GinacRegressor(std::shared_ptr<const gen::PipelineResult> p, const std::string& name) : p_(std::move(p)) {
    for (const auto& f : p_->functions)
      if (f.name == name) prog_ = &f.program;
    if (!prog_) throw std::runtime_error("GiNaC baseline: no function " + name);
  }
  void operator()(const State& s, double* Y) const {
    const gen::Model& m = p_->model;
    GiNaC::exmap mp;
    for (int j = 0; j < m.n; ++j) {
      mp[m.s[j]] = GiNaC::numeric(std::sin(s.q[j]));
      mp[m.c[j]] = GiNaC::numeric(std::cos(s.q[j]));
      mp[m.q[j]] = GiNaC::numeric(s.q[j]);
      mp[m.qd[j]] = GiNaC::numeric(s.qd[j]);
      mp[m.qdd[j]] = GiNaC::numeric(s.qdd[j]);
      mp[m.sigma[j]] = GiNaC::numeric(s.sigma[j]);
      mp[m.sigmad[j]] = GiNaC::numeric(s.sigmad[j]);
      mp[m.sgn[j]] = GiNaC::numeric(s.qd[j] > 0 ? 1 : (s.qd[j] < 0 ? -1 : 0));
    }
    for (const auto& st : prog_->steps) mp[st.symbol] = GiNaC::evalf(st.value.subs(mp));
    for (size_t i = 0; i < prog_->outputs.size(); ++i) {
      const GiNaC::ex e = GiNaC::evalf(prog_->outputs[i].value.subs(mp));
      if (!GiNaC::is_a<GiNaC::numeric>(e)) throw std::runtime_error("GiNaC baseline: entry did not evaluate");
      Y[i] = GiNaC::ex_to<GiNaC::numeric>(e).to_double();
    }
  }

 private:
  std::shared_ptr<const gen::PipelineResult> p_;
  const gen::Program* prog_ = nullptr;
};

// ------------------------------------------------------------------------------------------------
// Checks: every variant against the generated code on the same states, before any timing.

using Fn = std::function<void(const State&, double*)>;

struct CheckFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void check_same(const std::string& what, const Fn& variant, const Fn& reference, size_t size,
                const std::vector<State>& states, size_t count, double tol = 1e-9) {
  std::vector<double> a(size), b(size);
  double worst = 0;
  for (size_t k = 0; k < std::min(count, states.size()); ++k) {
    variant(states[k], a.data());
    reference(states[k], b.data());
    double scale = 1;
    for (double v : b) scale = std::max(scale, std::abs(v));
    for (size_t i = 0; i < size; ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / scale);
  }
  std::printf("check %-48s max |diff| / max(1, |ref|) = %.2e over %zu states\n", what.c_str(), worst,
              std::min(count, states.size()));
  if (!(worst <= tol)) throw CheckFailed("bench check failed: " + what);
}

// ------------------------------------------------------------------------------------------------
// Registration.

void timed_loop(benchmark::State& st, const std::vector<State>& S, size_t out_size, const Fn& f) {
  std::vector<double> Y(out_size, 0.0);
  size_t i = 0;
  for (auto _ : st) {
    f(S[i], Y.data());
    benchmark::DoNotOptimize(Y.data());
    benchmark::ClobberMemory();
    if (++i == S.size()) i = 0;
  }
}

// The direct calls are wrapped in lambdas taking State, which the compiler inlines into the
// timed loop via the template below (no std::function on the hot path of fast variants).
template <class F>
void reg_direct(const std::string& name, const std::vector<State>* S, size_t out_size, F f) {
  benchmark::RegisterBenchmark(name.c_str(), [S, out_size, f](benchmark::State& st) {
    std::vector<double> Y(out_size, 0.0);
    size_t i = 0;
    for (auto _ : st) {
      f((*S)[i], Y.data());
      benchmark::DoNotOptimize(Y.data());
      benchmark::ClobberMemory();
      if (++i == S->size()) i = 0;
    }
  });
}

void reg_fn(const std::string& name, const std::vector<State>* S, size_t out_size, Fn f,
            benchmark::TimeUnit unit = benchmark::kNanosecond) {
  benchmark::RegisterBenchmark(name.c_str(), [S, out_size, f](benchmark::State& st) { timed_loop(st, *S, out_size, f); })
      ->Unit(unit);
}

void matvec(const double* Y, const double* p, int rows, int cols, double* out) {
  for (int i = 0; i < rows; ++i) {
    double s = 0;
    for (int k = 0; k < cols; ++k) s += Y[i * cols + k] * p[k];
    out[i] = s;
  }
}

struct Robots {
  NumericRobot smart3, puma;
  std::vector<State> s3, pu;
  std::vector<double> s3_theta, s3_pi, pu_theta, pu_pi;
  dynreg::paper::Smart3Constants paper{};
  std::shared_ptr<gen::PipelineResult> s3_sym, pu_sym;
};

// Y_x (3 x 16) of the SMART-3, generated and by the runtime's numeric path.
Fn smart3_task_generated() {
  return [](const State& s, double* Y) {
    if (smart3_task_regressor(s.q, s.qd, s.sigma, s.sigmad, 0.0, Y) != 0) throw CheckFailed("smart3_task_regressor: singular");
  };
}
Fn smart3_task_numeric() {
  auto arm = std::make_shared<dynreg::control::Manipulator>(DYNREG_ROBOT_MODEL(smart3));
  return [arm](const State& s, double* Y) {
    using Eigen::Map;
    const Eigen::MatrixXd Yx = dynreg::control::task_space_regressor_numeric(
        *arm, Map<const Eigen::VectorXd>(s.q, 3), Map<const Eigen::VectorXd>(s.qd, 3), Map<const Eigen::Vector3d>(s.sigma),
        Map<const Eigen::Vector3d>(s.sigmad));
    Map<Eigen::Matrix<double, 3, 16, Eigen::RowMajor>> out(Y);
    out = Yx;
  };
}

void setup_and_check(Robots& R, bool with_ginac) {
  const gen::RobotDescription d3 = gen::parse_robot_file(robot_file("smart3"));
  const gen::RobotDescription dp = gen::parse_robot_file(robot_file("puma560"));
  R.smart3 = numeric_robot(d3);
  R.puma = numeric_robot(dp);
  if (R.smart3.n != smart3_DOF || R.smart3.num_std() != smart3_NUM_STD_PARAMS || R.puma.n != puma560_DOF ||
      R.puma.num_std() != puma560_NUM_STD_PARAMS)
    throw CheckFailed("robot files and generated code disagree on sizes: regenerate generated/");
  R.s3 = random_states(smart3_DOF, 1);
  R.pu = random_states(puma560_DOF, 2);
  R.s3_theta.resize(smart3_NUM_STD_PARAMS);
  R.s3_pi.resize(smart3_NUM_BASE_PARAMS);
  R.pu_theta.resize(puma560_NUM_STD_PARAMS);
  R.pu_pi.resize(puma560_NUM_BASE_PARAMS);
  smart3_nominal_standard_parameters(R.s3_theta.data());
  smart3_base_parameters(R.s3_theta.data(), R.s3_pi.data());
  puma560_nominal_standard_parameters(R.pu_theta.data());
  puma560_base_parameters(R.pu_theta.data(), R.pu_pi.data());
  R.paper = {R.smart3.joints[1].a, R.smart3.joints[0].gear_ratio, R.smart3.joints[1].gear_ratio,
             R.smart3.joints[2].gear_ratio, -R.smart3.gravity[2]};

  using namespace dynreg::bench;
  const NumericRobot* s3g = &R.smart3;
  const NumericRobot* pug = &R.puma;
  // SMART-3, Slotine-Li.
  const Fn gen_s3_sl = [](const State& s, double* Y) { smart3_regressor(s.q, s.qd, s.sigma, s.sigmad, Y); };
  check_same("smart3 slotine_li naive", [](const State& s, double* Y) { smart3_naive_regressor(s.q, s.qd, s.sigma, s.sigmad, Y); },
             gen_s3_sl, 48, R.s3, kStates);
  check_same("smart3 slotine_li naive_calls", [](const State& s, double* Y) {
    smart3_naive_calls_regressor(s.q, s.qd, s.sigma, s.sigmad, Y);
  }, gen_s3_sl, 48, R.s3, kStates);
  const auto paper = R.paper;
  check_same("smart3 slotine_li paper (corrected)", [paper](const State& s, double* Y) {
    dynreg::paper::smart3_regressor(paper, s.q, s.qd, s.sigma, s.sigmad, Y);
  }, gen_s3_sl, 48, R.s3, kStates);
  // SMART-3 inverse dynamics.
  const Fn gen_s3_id = [](const State& s, double* Y) { smart3_regressor_id(s.q, s.qd, s.qdd, Y); };
  check_same("smart3 id naive", [](const State& s, double* Y) { smart3_naive_regressor_id(s.q, s.qd, s.qdd, Y); },
             gen_s3_id, 48, R.s3, kStates);
  check_same("smart3 id naive_calls", [](const State& s, double* Y) { smart3_naive_calls_regressor_id(s.q, s.qd, s.qdd, Y); },
             gen_s3_id, 48, R.s3, kStates);
  check_same("smart3 id paper (sigma = qd, sigmad = qdd)", [paper](const State& s, double* Y) {
    dynreg::paper::smart3_regressor(paper, s.q, s.qd, s.qd, s.qdd, Y);
  }, gen_s3_id, 48, R.s3, kStates);
  const size_t s3_std = smart3_DOF * smart3_NUM_STD_PARAMS, pu_std = puma560_DOF * puma560_NUM_STD_PARAMS;
  check_same("smart3 id numeric_rnea (standard params)", [s3g](const State& s, double* Y) {
    rnea_regressor_std(*s3g, s.q, s.qd, s.qdd, Y);
  }, [](const State& s, double* Y) { smart3_regressor_std(s.q, s.qd, s.qd, s.qdd, Y); }, s3_std, R.s3, kStates);
  // Puma 560 inverse dynamics.
  const Fn gen_pu_id = [](const State& s, double* Y) { puma560_regressor_id(s.q, s.qd, s.qdd, Y); };
#ifdef DYNREG_BENCH_PUMA560_NAIVE
  check_same("puma560 id naive", [](const State& s, double* Y) { puma560_naive_regressor_id(s.q, s.qd, s.qdd, Y); },
             gen_pu_id, 216, R.pu, kStates);
  check_same("puma560 id naive_calls", [](const State& s, double* Y) { puma560_naive_calls_regressor_id(s.q, s.qd, s.qdd, Y); },
             gen_pu_id, 216, R.pu, 16);
#endif
  check_same("puma560 id numeric_rnea (standard params)", [pug](const State& s, double* Y) {
    rnea_regressor_std(*pug, s.q, s.qd, s.qdd, Y);
  }, [](const State& s, double* Y) { puma560_regressor_std(s.q, s.qd, s.qd, s.qdd, Y); }, pu_std, R.pu, kStates);
  // tau.
  const double* pp = R.pu_pi.data();
  const double* pt = R.pu_theta.data();
  const Fn gen_pu_tau = [pp](const State& s, double* tau) {
    double Y[216];
    puma560_regressor_id(s.q, s.qd, s.qdd, Y);
    matvec(Y, pp, 6, 36, tau);
  };
  check_same("puma560 tau numeric_rnea", [pug, pt](const State& s, double* tau) { rnea_tau(*pug, s.q, s.qd, s.qdd, pt, tau); },
             gen_pu_tau, 6, R.pu, kStates);
  auto chain = std::make_shared<KDL::Chain>(kdl_chain(R.puma, pt));
  auto solver = std::make_shared<KDL::ChainIdSolver_RNE>(*chain, KDL::Vector(R.puma.gravity[0], R.puma.gravity[1], R.puma.gravity[2]));
  check_same("puma560 tau kdl_rne", [chain, solver](const State& s, double* tau) {
    KDL::JntArray q(6), qd(6), qdd(6), t(6);
    for (int i = 0; i < 6; ++i) q(i) = s.q[i], qd(i) = s.qd[i], qdd(i) = s.qdd[i];
    KDL::Wrenches f(6, KDL::Wrench::Zero());
    if (solver->CartToJnt(q, qd, qdd, f, t) < 0) throw CheckFailed("KDL CartToJnt failed");
    for (int i = 0; i < 6; ++i) tau[i] = t(i);
  }, gen_pu_tau, 6, R.pu, kStates);

  // SMART-3 task-space regressor: the generated function against the runtime's numeric J^-T Y
  // (r, rd taken from the states' sigma, sigmad).
  check_same("smart3 task numeric (runtime J^-T Y)", smart3_task_numeric(), smart3_task_generated(), 48, R.s3, kStates,
             1e-7);

  if (with_ginac) {
    R.s3_sym = std::make_shared<gen::PipelineResult>(gen::run_pipeline(robot_file("smart3"), gen::EmitOptions{}));
    R.pu_sym = std::make_shared<gen::PipelineResult>(gen::run_pipeline(robot_file("puma560"), gen::EmitOptions{}));
    check_same("smart3 slotine_li ginac", GinacRegressor(R.s3_sym, "regressor"), gen_s3_sl, 48, R.s3, 8);
    check_same("smart3 id ginac", GinacRegressor(R.s3_sym, "regressor_id"), gen_s3_id, 48, R.s3, 8);
    check_same("puma560 id ginac", GinacRegressor(R.pu_sym, "regressor_id"), gen_pu_id, 216, R.pu, 2);
  }
}

void register_regressor_benchmarks(Robots& R, bool with_ginac) {
  using namespace dynreg::bench;
  const auto* s3 = &R.s3;
  const auto* pu = &R.pu;
  const auto paper = R.paper;
  const NumericRobot* s3g = &R.smart3;
  const NumericRobot* pug = &R.puma;

  // SMART-3, Slotine-Li form Y(q, qd, sigma, sigmad), 3 x 16.
  reg_direct("smart3_slotine_li/generated", s3, 48,
             [](const State& s, double* Y) { smart3_regressor(s.q, s.qd, s.sigma, s.sigmad, Y); });
  reg_direct("smart3_slotine_li/naive", s3, 48,
             [](const State& s, double* Y) { smart3_naive_regressor(s.q, s.qd, s.sigma, s.sigmad, Y); });
  reg_direct("smart3_slotine_li/naive_calls", s3, 48,
             [](const State& s, double* Y) { smart3_naive_calls_regressor(s.q, s.qd, s.sigma, s.sigmad, Y); });
  if (with_ginac) reg_fn("smart3_slotine_li/ginac", s3, 48, GinacRegressor(R.s3_sym, "regressor"), benchmark::kMicrosecond);
  reg_direct("smart3_slotine_li/paper", s3, 48, [paper](const State& s, double* Y) {
    dynreg::paper::smart3_regressor(paper, s.q, s.qd, s.sigma, s.sigmad, Y);
  });

  // SMART-3, task-space regressor Y_x(q, qd, r, rd), 3 x 16 (r, rd = the states' sigma, sigmad).
  reg_direct("smart3_task/generated", s3, 48, smart3_task_generated());
  reg_direct("smart3_task/numeric", s3, 48, smart3_task_numeric());

  // SMART-3, inverse-dynamics form Y(q, qd, qdd), 3 x 16 (numeric: 3 x 33 standard).
  reg_direct("smart3_id/generated", s3, 48, [](const State& s, double* Y) { smart3_regressor_id(s.q, s.qd, s.qdd, Y); });
  reg_direct("smart3_id/naive", s3, 48, [](const State& s, double* Y) { smart3_naive_regressor_id(s.q, s.qd, s.qdd, Y); });
  reg_direct("smart3_id/naive_calls", s3, 48,
             [](const State& s, double* Y) { smart3_naive_calls_regressor_id(s.q, s.qd, s.qdd, Y); });
  if (with_ginac) reg_fn("smart3_id/ginac", s3, 48, GinacRegressor(R.s3_sym, "regressor_id"), benchmark::kMicrosecond);
  reg_direct("smart3_id/paper", s3, 48, [paper](const State& s, double* Y) {
    dynreg::paper::smart3_regressor(paper, s.q, s.qd, s.qd, s.qdd, Y);
  });
  reg_direct("smart3_id/generated_std", s3, smart3_DOF * smart3_NUM_STD_PARAMS,
             [](const State& s, double* Y) { smart3_regressor_std(s.q, s.qd, s.qd, s.qdd, Y); });
  reg_direct("smart3_id/numeric_rnea_std", s3, smart3_DOF * smart3_NUM_STD_PARAMS,
             [s3g](const State& s, double* Y) { rnea_regressor_std(*s3g, s.q, s.qd, s.qdd, Y); });

  // Puma 560, inverse-dynamics form, 6 x 36 (standard: 6 x 60).
  reg_direct("puma560_id/generated", pu, 216, [](const State& s, double* Y) { puma560_regressor_id(s.q, s.qd, s.qdd, Y); });
#ifdef DYNREG_BENCH_PUMA560_NAIVE
  reg_direct("puma560_id/naive", pu, 216, [](const State& s, double* Y) { puma560_naive_regressor_id(s.q, s.qd, s.qdd, Y); });
  reg_direct("puma560_id/naive_calls", pu, 216,
             [](const State& s, double* Y) { puma560_naive_calls_regressor_id(s.q, s.qd, s.qdd, Y); });
#endif
  if (with_ginac) reg_fn("puma560_id/ginac", pu, 216, GinacRegressor(R.pu_sym, "regressor_id"), benchmark::kMillisecond);
  reg_direct("puma560_id/generated_std", pu, puma560_DOF * puma560_NUM_STD_PARAMS,
             [](const State& s, double* Y) { puma560_regressor_std(s.q, s.qd, s.qd, s.qdd, Y); });
  reg_direct("puma560_id/numeric_rnea_std", pu, puma560_DOF * puma560_NUM_STD_PARAMS,
             [pug](const State& s, double* Y) { rnea_regressor_std(*pug, s.q, s.qd, s.qdd, Y); });

  // tau = Y pi against numeric inverse dynamics (Puma 560, nominal parameters of the robot file).
  const double* pp = R.pu_pi.data();
  const double* pt = R.pu_theta.data();
  reg_direct("puma560_tau/generated", pu, 6, [pp](const State& s, double* tau) {
    double Y[216];
    puma560_regressor_id(s.q, s.qd, s.qdd, Y);
    matvec(Y, pp, 6, 36, tau);
  });
#ifdef DYNREG_BENCH_PUMA560_NAIVE
  reg_direct("puma560_tau/naive", pu, 6, [pp](const State& s, double* tau) {
    double Y[216];
    puma560_naive_regressor_id(s.q, s.qd, s.qdd, Y);
    matvec(Y, pp, 6, 36, tau);
  });
#endif
  reg_direct("puma560_tau/numeric_rnea", pu, 6,
             [pug, pt](const State& s, double* tau) { rnea_tau(*pug, s.q, s.qd, s.qdd, pt, tau); });
  {
    auto chain = std::make_shared<KDL::Chain>(kdl_chain(R.puma, pt));
    auto solver = std::make_shared<KDL::ChainIdSolver_RNE>(*chain, KDL::Vector(R.puma.gravity[0], R.puma.gravity[1], R.puma.gravity[2]));
    // KDL's inputs are prepared before the loop too, in its own JntArray type.
    struct KdlIn {
      KDL::JntArray q, qd, qdd;
    };
    auto in = std::make_shared<std::vector<KdlIn>>();
    for (const State& s : R.pu) {
      KdlIn k{KDL::JntArray(6), KDL::JntArray(6), KDL::JntArray(6)};
      for (int i = 0; i < 6; ++i) k.q(i) = s.q[i], k.qd(i) = s.qd[i], k.qdd(i) = s.qdd[i];
      in->push_back(k);
    }
    benchmark::RegisterBenchmark("puma560_tau/kdl_rne", [chain, solver, in](benchmark::State& st) {
      KDL::JntArray tau(6);
      KDL::Wrenches f(6, KDL::Wrench::Zero());
      size_t i = 0;
      for (auto _ : st) {
        const KdlIn& k = (*in)[i];
        solver->CartToJnt(k.q, k.qd, k.qdd, f, tau);
        benchmark::DoNotOptimize(tau.data.data());
        benchmark::ClobberMemory();
        if (++i == in->size()) i = 0;
      }
    });
  }
  const double* sp = R.s3_pi.data();
  const double* st_ = R.s3_theta.data();
  reg_direct("smart3_tau/generated", s3, 3, [sp](const State& s, double* tau) {
    double Y[48];
    smart3_regressor_id(s.q, s.qd, s.qdd, Y);
    matvec(Y, sp, 3, 16, tau);
  });
  reg_direct("smart3_tau/numeric_rnea", s3, 3,
             [s3g, st_](const State& s, double* tau) { rnea_tau(*s3g, s.q, s.qd, s.qdd, st_, tau); });
}

void register_generation_benchmarks(const std::vector<std::string>& robots) {
  for (const std::string& r : robots) {
    const std::string file = robot_file(r);
    benchmark::RegisterBenchmark(("generate/" + r).c_str(), [file](benchmark::State& st) {
      double parse = 0, derive = 0, reduce = 0, emit = 0;
      for (auto _ : st) {
        gen::PipelineResult p = gen::run_pipeline(file, gen::EmitOptions{});
        benchmark::DoNotOptimize(p.code.files.data());
        parse += p.seconds_parse, derive += p.seconds_derive, reduce += p.seconds_reduce, emit += p.seconds_optimize + p.seconds_emit;
      }
      const double k = static_cast<double>(st.iterations());
      st.counters["parse_s"] = parse / k;
      st.counters["derive_s"] = derive / k;
      st.counters["reduce_s"] = reduce / k;
      st.counters["optimize_emit_s"] = emit / k;
    })->Unit(benchmark::kMillisecond)->Iterations(1);
  }
}

// ------------------------------------------------------------------------------------------------
// Reporting.

class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  struct Row {
    std::string name;
    double cpu_ns, real_ns;
    int64_t iterations;
  };
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      // With --benchmark_repetitions, keep the median aggregate; otherwise the single run.
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      if (r.run_type == Run::RT_Iteration && r.repetitions > 1) continue;
      const double to_ns = 1e9 / benchmark::GetTimeUnitMultiplier(r.time_unit);
      rows.push_back({r.run_name.str(), r.GetAdjustedCPUTime() * to_ns, r.GetAdjustedRealTime() * to_ns, r.iterations});
    }
  }
  std::vector<Row> rows;
};

std::string human(double ns) {
  char b[64];
  if (ns < 1e3) std::snprintf(b, sizeof b, "%.1f ns", ns);
  else if (ns < 1e6) std::snprintf(b, sizeof b, "%.2f us", ns / 1e3);
  else if (ns < 1e9) std::snprintf(b, sizeof b, "%.2f ms", ns / 1e6);
  else std::snprintf(b, sizeof b, "%.2f s", ns / 1e9);
  return b;
}

std::string strip_suffix(const std::string& name) {  // "a/b/iterations:1" -> "a/b"
  std::string s = name;
  for (;;) {
    const auto k = s.rfind('/');
    if (k == std::string::npos) return s;
    const std::string last = s.substr(k + 1);
    if (last.find(':') == std::string::npos) return s;
    s = s.substr(0, k);
  }
}

std::string time_table(const std::vector<CollectingReporter::Row>& rows) {
  std::map<std::string, double> ref;
  for (const auto& r : rows) {
    const std::string n = strip_suffix(r.name);
    const auto k = n.rfind('/');
    if (k != std::string::npos && n.substr(k + 1) == "generated") ref[n.substr(0, k)] = r.cpu_ns;
  }
  std::ostringstream o;
  o << "| benchmark | variant | ns/call | per call | x generated |\n|---|---|---:|---:|---:|\n";
  for (const auto& r : rows) {
    const std::string n = strip_suffix(r.name);
    const auto k = n.rfind('/');
    const std::string group = k == std::string::npos ? n : n.substr(0, k);
    const std::string variant = k == std::string::npos ? "" : n.substr(k + 1);
    char ns[64], ratio[64] = "-";
    std::snprintf(ns, sizeof ns, r.cpu_ns < 1e5 ? "%.1f" : "%.4g", r.cpu_ns);
    if (ref.count(group)) std::snprintf(ratio, sizeof ratio, "%.2f", r.cpu_ns / ref[group]);
    o << "| " << group << " | " << variant << " | " << ns << " | " << human(r.cpu_ns) << " | " << ratio << " |\n";
  }
  return o.str();
}

std::string ops_table(const std::vector<std::string>& robots) {
  std::ostringstream o;
  o << "| function | before mul | before add | before calls | after mul | after add | after calls | after/before (total) |\n"
       "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const std::string& r : robots) {
    const std::string h = source_dir + "/generated/" + r + "/" + r + ".h";
    const auto lines = dynreg::bench::read_op_counts(h);
    if (lines.empty()) o << "| " << r << ": no `// ops` lines in " << h << " | | | | | | | |\n";
    for (const auto& l : lines) {
      const long b = l.before_mul + l.before_add + l.before_calls, a = l.after_mul + l.after_add + l.after_calls;
      char ratio[32] = "-";
      if (b > 0) std::snprintf(ratio, sizeof ratio, "%.3f", static_cast<double>(a) / static_cast<double>(b));
      o << "| " << l.function << " | " << l.before_mul << " | " << l.before_add << " | " << l.before_calls << " | "
        << l.after_mul << " | " << l.after_add << " | " << l.after_calls << " | " << ratio << " |\n";
    }
  }
  return o.str();
}

std::string machine_line() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  std::ostringstream o;
  o << model << ", " << std::thread::hardware_concurrency() << " logical CPUs; compiler " << __VERSION__ << "; flags "
    << DYNREG_BENCH_FLAGS;
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest{argv[0]};
  std::string dump, tables_out;
  bool with_ginac = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--dump-geometry" && i + 1 < argc) dump = argv[++i];
    else if (a == "--source-dir" && i + 1 < argc) source_dir = argv[++i];
    else if (a == "--tables-out" && i + 1 < argc) tables_out = argv[++i];
    else if (a == "--no-ginac") with_ginac = false;
    else rest.push_back(argv[i]);
  }
  try {
    if (!dump.empty()) {
      dynreg::bench::write_geometry(stdout, numeric_robot(gen::parse_robot_file(dump)));
      return 0;
    }
    int bargc = static_cast<int>(rest.size());
    benchmark::Initialize(&bargc, rest.data());
    if (benchmark::ReportUnrecognizedArguments(bargc, rest.data())) return 2;

    const std::vector<std::string> robots = split(DYNREG_BENCH_ROBOTS, ',');
    Robots R;
    setup_and_check(R, with_ginac);
    register_regressor_benchmarks(R, with_ginac);
    dynreg::bench::register_casestudy_benchmarks();
    register_generation_benchmarks(robots);

    CollectingReporter rep;
    benchmark::RunSpecifiedBenchmarks(&rep);
    benchmark::Shutdown();

    std::ostringstream t;
    t << "Machine: " << machine_line() << "\n\n";
    t << "Table 1. Time per call (CPU time, Google Benchmark), ratio to the optimized generated code of the same "
         "group in this run.\n\n"
      << time_table(rep.rows) << "\n";
    t << "Table 2. Operation counts per call of the generated functions, from the `// ops` lines of "
         "generated/<robot>/<robot>.h (before: expanded, nothing shared; after: Horner, CSE, sincos once).\n\n"
      << ops_table(robots);
    std::cout << "\n" << t.str() << std::flush;
    if (!tables_out.empty()) {
      std::ofstream f(tables_out);
      f << t.str();
      if (!f) throw std::runtime_error("cannot write " + tables_out);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynreg_bench: %s\n", e.what());
    return 1;
  }
}
