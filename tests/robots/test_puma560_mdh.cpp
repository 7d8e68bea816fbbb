// The Puma 560 in modified DH (robots/puma560_mdh.yaml) is the same physical robot as the
// standard-DH Puma 560 (robots/puma560.yaml): the first test of dynreg's modified-DH path.
//
// Link i is one rigid body carrying both its standard-DH frame S_i and its modified-DH frame M_i,
// with S_i = M_i Tx(a_i) Rx(alpha_i) (a_i, alpha_i of standard joint i). Standard parameters of
// link i given in S_i (about the origin of S_i, in S_i axes) are re-expressed in M_i exactly, so
// the same physical parameters drive both generated models, which must then agree in tau, B, C,
// g at random states (and agree with the numeric oracle of the standard model).
#include <catch2/catch.hpp>

#include "robot_table.hpp"

using namespace robots_test;

namespace {

// Standard -> modified DH link parameters for the Puma 560 (rigid: 60 parameters).
// A point at x_S in S_i is at x_M = R x_S + p in M_i, R = Rx(alpha_i), p = (a_i, 0, 0). Then
//   h_M = R h_S + m p,
//   I_M = R I_S R^T + 2 (p . R h_S) E - (R h_S p^T + p (R h_S)^T) + m (|p|^2 E - p p^T),
// from I = int (|x|^2 E - x x^T) dm with the tensor elements (Ixy = -int xy dm) of the file format.
Vec standard_to_modified(const RobotSpec& std_dh, const Vec& thS) {
  Vec thM(thS.size());
  for (int i = 0; i < std_dh.n(); ++i) {
    const double* t = &thS[10 * i];
    const double m = t[0];
    const Eigen::Vector3d h(t[1], t[2], t[3]);
    Eigen::Matrix3d I;
    I << t[4], t[5], t[6], t[5], t[7], t[8], t[6], t[8], t[9];
    const Eigen::Matrix3d R = Eigen::AngleAxisd(std_dh.joints[i].alpha, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Vector3d p(std_dh.joints[i].a, 0, 0);
    const Eigen::Vector3d Rh = R * h;
    const Eigen::Vector3d hM = Rh + m * p;
    const Eigen::Matrix3d E = Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d IM = R * I * R.transpose() + 2 * p.dot(Rh) * E - (Rh * p.transpose() + p * Rh.transpose()) +
                               m * (p.squaredNorm() * E - p * p.transpose());
    double* o = &thM[10 * i];
    o[0] = m, o[1] = hM(0), o[2] = hM(1), o[3] = hM(2);
    o[4] = IM(0, 0), o[5] = IM(0, 1), o[6] = IM(0, 2), o[7] = IM(1, 1), o[8] = IM(1, 2), o[9] = IM(2, 2);
  }
  return thM;
}

}  // namespace

TEST_CASE("puma560_mdh: the DH tables describe the same chain (entry i = a_{i-1}, alpha_{i-1}, d_i)", "[robots][mdh]") {
  const RobotSpec S = robot_named("puma560"), M = robot_named("puma560_mdh");
  REQUIRE(S.n() == M.n());
  for (int i = 0; i < S.n(); ++i) {
    CHECK(M.joints[i].d == S.joints[i].d);
    CHECK(M.joints[i].theta == S.joints[i].theta);
    CHECK(M.joints[i].a == (i == 0 ? 0.0 : S.joints[i - 1].a));
    CHECK(M.joints[i].alpha == (i == 0 ? 0.0 : S.joints[i - 1].alpha));
  }
  CHECK(S.joints.back().a == 0.0);  // so frame 6 is the same frame in both conventions
  CHECK(S.joints.back().alpha == 0.0);
}

TEST_CASE("puma560_mdh: the robot file's inertial data is puma560.yaml's, re-expressed", "[robots][mdh]") {
  const RobotSpec S = robot_named("puma560"), M = robot_named("puma560_mdh");
  Vec thS(S.abi.N), thM(M.abi.N);
  S.abi.nominal_standard_parameters(thS.data());
  M.abi.nominal_standard_parameters(thM.data());
  const Vec mapped = standard_to_modified(S, thS);
  for (int k = 0; k < S.abi.N; ++k) {
    INFO("theta " << k << ": " << puma560_mdh_standard_parameter_names[k]);
    CHECK(thM[k] == Approx(mapped[k]).margin(1e-12));
  }
}

TEST_CASE("puma560_mdh: tau, B, C, g, x equal the standard-DH Puma's for the same physical parameters", "[robots][mdh]") {
  const RobotSpec S = robot_named("puma560"), M = robot_named("puma560_mdh");
  const oracle::Robot o = S.oracle();
  std::mt19937_64 rng(4711);
  double w_id = 0, w_sl = 0, w_B = 0, w_C = 0, w_g = 0, w_x = 0, w_oracle = 0;
  for (int k = 0; k < 100; ++k) {
    const Vec thS = random_theta(S, rng);
    const Vec thM = standard_to_modified(S, thS);
    const Vec piS = base_of(S, thS), piM = base_of(M, thM);
    const State s = random_state(S, rng);
    w_id = std::max(w_id, rel_err(tau_id(M, s, piM), tau_id(S, s, piS)));
    w_sl = std::max(w_sl, rel_err(tau_sl(M, s, piM), tau_sl(S, s, piS)));
    w_B = std::max(w_B, rel_err(mass(M, s.q, piM), mass(S, s.q, piS)));
    w_C = std::max(w_C, rel_err(coriolis(M, s.q, s.qd, piM), coriolis(S, s.q, s.qd, piS)));
    w_g = std::max(w_g, rel_err(grav(M, s.q, piM), grav(S, s.q, piS)));
    w_oracle = std::max(w_oracle, rel_err(tau_id(M, s, piM), oracle::rnea(o, s.q, s.qd, s.qdd, thS)));
    Vec xS(3), xM(3);
    S.abi.position(s.q.data(), xS.data());
    M.abi.position(s.q.data(), xM.data());
    w_x = std::max(w_x, rel_err(xM, xS));
  }
  CHECK(w_id < 1e-10);
  CHECK(w_sl < 1e-10);
  CHECK(w_B < 1e-10);
  CHECK(w_C < 1e-10);
  CHECK(w_g < 1e-10);
  CHECK(w_x < 1e-12);
  CHECK(w_oracle < 1e-10);
}

TEST_CASE("puma560_mdh: same number of base parameters and the same identifiable combinations", "[robots][mdh]") {
  // Base parameters are a basis of the same space of dynamics: for random theta_S, the maps
  // theta_S -> pi_S and theta_S -> pi_M(theta_M(theta_S)) have the same kernel, so stacking them
  // gives rank 36, not 72.
  const RobotSpec S = robot_named("puma560"), M = robot_named("puma560_mdh");
  REQUIRE(S.abi.p == M.abi.p);
  const int N = S.abi.N, p = S.abi.p;
  Eigen::MatrixXd PS(p, N), PM(p, N);
  for (int c = 0; c < N; ++c) {
    Vec e(N, 0.0);
    e[c] = 1.0;
    const Vec a = base_of(S, e), b = base_of(M, standard_to_modified(S, e));
    for (int i = 0; i < p; ++i) PS(i, c) = a[i], PM(i, c) = b[i];
  }
  Eigen::MatrixXd both(2 * p, N);
  both << PS, PM;
  CHECK(numeric_rank(PS).rank == p);
  CHECK(numeric_rank(both).rank == p);
}
