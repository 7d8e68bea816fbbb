// Tiny driver for bench/callgrind.sh: calls ONE variant K times on prepared random states.
// Built once per variant with -DDYNREG_VARIANT_<name> (and -O2 -mno-avx512f); the script runs it
// under valgrind --tool=callgrind with K calls and with 0 calls, and (Ir(K) - Ir(0)) / K is the
// number of instructions per call: the set-up (states, parameters, KDL chain) cancels out, the
// loop's own few instructions and the libm sin/cos the variant calls stay in.
//
// usage: driver K GEOMETRY_FILE   (GEOMETRY_FILE from `dynreg_bench --dump-geometry ROBOT.yaml`;
//                                  needed by the numeric and KDL variants only)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "geometry_io.hpp"
#include "numeric_rnea.hpp"

#if defined(DYNREG_VARIANT_puma560_tau_kdl_rne)
#include <kdl/jntarray.hpp>

#include "kdl_chain.hpp"
#endif
#if defined(DYNREG_VARIANT_smart3_task_numeric)
#include "control/task_space.hpp"
#endif
#include "paper/smart3_paper.hpp"
#include "puma560/puma560.h"
#include "smart3/smart3.h"
#if defined(DYNREG_NAIVE)
#include "puma560_naive/puma560_naive.h"
#include "puma560_naive_calls/puma560_naive_calls.h"
#include "smart3_naive/smart3_naive.h"
#include "smart3_naive_calls/smart3_naive_calls.h"
#endif

using namespace dynreg::bench;

namespace {

struct State {
  double q[kMaxDof], qd[kMaxDof], qdd[kMaxDof], sigma[kMaxDof], sigmad[kMaxDof];
};

std::vector<State> states(int n) {
  std::mt19937_64 rng(7);
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53); };
  std::vector<State> s(256);
  for (State& x : s) {
    std::memset(&x, 0, sizeof x);
    for (int i = 0; i < n; ++i) {
      x.q[i] = u(-M_PI, M_PI), x.qd[i] = u(-2, 2), x.qdd[i] = u(-5, 5);
      x.sigma[i] = u(-2, 2), x.sigmad[i] = u(-5, 5);
    }
  }
  return s;
}

void matvec(const double* Y, const double* p, int rows, int cols, double* out) {
  for (int i = 0; i < rows; ++i) {
    double s = 0;
    for (int k = 0; k < cols; ++k) s += Y[i * cols + k] * p[k];
    out[i] = s;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s K GEOMETRY_FILE\n", argv[0]);
    return 2;
  }
  const long K = std::atol(argv[1]);
  const NumericRobot robot = read_geometry(argv[2]);
  const std::vector<State> S = states(robot.n);
  static double out[kMaxDof * 200];
  static double theta[200], pi[200];
  const dynreg::paper::Smart3Constants paper{robot.joints[1].a, robot.joints[0].gear_ratio, robot.joints[1].gear_ratio,
                                             robot.joints[2].gear_ratio, -robot.gravity[2]};
  (void)paper;
  (void)theta;
  (void)pi;

#if defined(DYNREG_VARIANT_puma560_tau_generated) || defined(DYNREG_VARIANT_puma560_tau_naive) || \
    defined(DYNREG_VARIANT_puma560_tau_fused) || defined(DYNREG_VARIANT_puma560_B_generated) || \
    defined(DYNREG_VARIANT_puma560_C_generated) || \
    defined(DYNREG_VARIANT_puma560_tau_numeric_rnea) || defined(DYNREG_VARIANT_puma560_tau_kdl_rne)
  puma560_nominal_standard_parameters(theta);
  puma560_base_parameters(theta, pi);
#endif
#if defined(DYNREG_VARIANT_smart3_tau_generated) || defined(DYNREG_VARIANT_smart3_tau_numeric_rnea) || \
    defined(DYNREG_VARIANT_smart3_tau_fused)
  smart3_nominal_standard_parameters(theta);
  smart3_base_parameters(theta, pi);
#endif
#if defined(DYNREG_VARIANT_puma560_tau_kdl_rne)
  const KDL::Chain chain = kdl_chain(robot, theta);
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(robot.gravity[0], robot.gravity[1], robot.gravity[2]));
  std::vector<KDL::JntArray> kq, kqd, kqdd;
  for (const State& s : S) {
    KDL::JntArray a(robot.n), b(robot.n), c(robot.n);
    for (int i = 0; i < robot.n; ++i) a(i) = s.q[i], b(i) = s.qd[i], c(i) = s.qdd[i];
    kq.push_back(a), kqd.push_back(b), kqdd.push_back(c);
  }
  KDL::JntArray ktau(robot.n);
  KDL::Wrenches fext(robot.n, KDL::Wrench::Zero());
#endif

#if defined(DYNREG_VARIANT_smart3_task_numeric)
  const dynreg::control::Manipulator arm(DYNREG_ROBOT_MODEL(smart3));
#endif

  for (long k = 0; k < K; ++k) {
    const State& s = S[static_cast<size_t>(k) & 255];
    (void)s;
#if defined(DYNREG_VARIANT_smart3_slotine_li_generated)
    smart3_regressor(s.q, s.qd, s.sigma, s.sigmad, out);
#elif defined(DYNREG_VARIANT_smart3_slotine_li_naive)
    smart3_naive_regressor(s.q, s.qd, s.sigma, s.sigmad, out);
#elif defined(DYNREG_VARIANT_smart3_slotine_li_naive_calls)
    smart3_naive_calls_regressor(s.q, s.qd, s.sigma, s.sigmad, out);
#elif defined(DYNREG_VARIANT_smart3_slotine_li_paper)
    dynreg::paper::smart3_regressor(paper, s.q, s.qd, s.sigma, s.sigmad, out);
#elif defined(DYNREG_VARIANT_smart3_id_generated)
    smart3_regressor_id(s.q, s.qd, s.qdd, out);
#elif defined(DYNREG_VARIANT_smart3_id_naive)
    smart3_naive_regressor_id(s.q, s.qd, s.qdd, out);
#elif defined(DYNREG_VARIANT_smart3_id_naive_calls)
    smart3_naive_calls_regressor_id(s.q, s.qd, s.qdd, out);
#elif defined(DYNREG_VARIANT_smart3_id_paper)
    dynreg::paper::smart3_regressor(paper, s.q, s.qd, s.qd, s.qdd, out);
#elif defined(DYNREG_VARIANT_smart3_id_generated_std)
    smart3_regressor_std(s.q, s.qd, s.qd, s.qdd, out);
#elif defined(DYNREG_VARIANT_smart3_id_numeric_rnea_std)
    rnea_regressor_std(robot, s.q, s.qd, s.qdd, out);
#elif defined(DYNREG_VARIANT_puma560_id_generated)
    puma560_regressor_id(s.q, s.qd, s.qdd, out);
#elif defined(DYNREG_VARIANT_puma560_id_naive)
    puma560_naive_regressor_id(s.q, s.qd, s.qdd, out);
#elif defined(DYNREG_VARIANT_puma560_id_naive_calls)
    puma560_naive_calls_regressor_id(s.q, s.qd, s.qdd, out);
#elif defined(DYNREG_VARIANT_puma560_id_generated_std)
    puma560_regressor_std(s.q, s.qd, s.qd, s.qdd, out);
#elif defined(DYNREG_VARIANT_puma560_id_numeric_rnea_std)
    rnea_regressor_std(robot, s.q, s.qd, s.qdd, out);
#elif defined(DYNREG_VARIANT_puma560_tau_generated)
    double Y[216];
    puma560_regressor_id(s.q, s.qd, s.qdd, Y);
    matvec(Y, pi, 6, 36, out);
#elif defined(DYNREG_VARIANT_puma560_tau_fused)
    puma560_inverse_dynamics(s.q, s.qd, s.qdd, pi, out);
#elif defined(DYNREG_VARIANT_puma560_B_generated)
    puma560_mass_matrix(s.q, pi, out);
#elif defined(DYNREG_VARIANT_puma560_C_generated)
    puma560_coriolis_matrix(s.q, s.qd, pi, out);
#elif defined(DYNREG_VARIANT_puma560_CTv_generated)
    puma560_coriolis_transpose_times(s.q, s.qd, pi, s.qd, out);
#elif defined(DYNREG_VARIANT_puma560_CTv_via_C)
    double C[36];  // C formed, then C^T qd: what the observer did before coriolis_transpose_times
    puma560_coriolis_matrix(s.q, s.qd, pi, C);
    for (int j = 0; j < 6; ++j) {
      out[j] = 0;
      for (int i = 0; i < 6; ++i) out[j] += C[i * 6 + j] * s.qd[i];
    }
#elif defined(DYNREG_VARIANT_puma560_tau_naive)
    double Y[216];
    puma560_naive_regressor_id(s.q, s.qd, s.qdd, Y);
    matvec(Y, pi, 6, 36, out);
#elif defined(DYNREG_VARIANT_puma560_tau_numeric_rnea)
    rnea_tau(robot, s.q, s.qd, s.qdd, theta, out);
#elif defined(DYNREG_VARIANT_puma560_tau_kdl_rne)
    const size_t j = static_cast<size_t>(k) & 255;
    solver.CartToJnt(kq[j], kqd[j], kqdd[j], fext, ktau);
    out[0] = ktau(0);
#elif defined(DYNREG_VARIANT_smart3_tau_generated)
    double Y[48];
    smart3_regressor_id(s.q, s.qd, s.qdd, Y);
    matvec(Y, pi, 3, 16, out);
#elif defined(DYNREG_VARIANT_smart3_tau_fused)
    smart3_inverse_dynamics(s.q, s.qd, s.qdd, pi, out);
#elif defined(DYNREG_VARIANT_smart3_tau_numeric_rnea)
    rnea_tau(robot, s.q, s.qd, s.qdd, theta, out);
#elif defined(DYNREG_VARIANT_smart3_task_generated)
    smart3_task_regressor(s.q, s.qd, s.sigma, s.sigmad, 0.0, out);  // r, rd = the states' sigma, sigmad
#elif defined(DYNREG_VARIANT_smart3_task_numeric)
    using Eigen::Map;
    const Eigen::MatrixXd Yx = dynreg::control::task_space_regressor_numeric(
        arm, Map<const Eigen::VectorXd>(s.q, 3), Map<const Eigen::VectorXd>(s.qd, 3), Map<const Eigen::Vector3d>(s.sigma),
        Map<const Eigen::Vector3d>(s.sigmad));
    Map<Eigen::Matrix<double, 3, 16, Eigen::RowMajor>> Y(out);
    Y = Yx;
#else
#error "no DYNREG_VARIANT_<name> defined"
#endif
    asm volatile("" : : "r"(out) : "memory");  // the outputs are used
  }
  std::printf("%.17g\n", out[0]);
  return 0;
}
