// The generated code against the independent numeric oracle (energy polarization + complex-step
// Christoffel symbols + recursive Newton-Euler, tests/oracle), for every robot of this test:
// Y pi(theta) = B sigmad + C sigma + g, Y_std theta likewise, the inverse-dynamics form against
// RNEA, B, C, g, and the kinematics, at >= 200 random states with random physical parameters.
#include <catch2/catch.hpp>

#include "robot_fixture.hpp"
#include "puma560/puma560.h"
#include "smart3/smart3.h"

#include <random>

using dynreg::RobotModel;
using oracle::Vec;

namespace {

struct Case {
  RobotModel model;
  std::string yaml;
};

std::vector<Case> cases() {
  return {{DYNREG_ROBOT_MODEL(smart3), std::string(DYNREG_SOURCE_DIR) + "/robots/smart3.yaml"},
          {DYNREG_ROBOT_MODEL(puma560), std::string(DYNREG_SOURCE_DIR) + "/robots/puma560.yaml"}};
}

double max_abs(const Vec& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

TEST_CASE("generated regressors equal the numeric oracle at random states", "[generator][oracle]") {
  for (const auto& c : cases()) {
    const RobotModel& M = c.model;
    oracle::Robot R = dynreg::test::oracle_robot(c.yaml);
    const int n = M.dof, p = M.num_base, N = M.num_std;
    REQUIRE(oracle::dof(R) == n);
    REQUIRE(oracle::num_std(R) == N);
    std::mt19937_64 rng(20261213);
    double worst = 0, worst_std = 0, worst_id = 0;
    for (int trial = 0; trial < 250; ++trial) {
      Vec theta = oracle::random_physical_parameters(R, rng);
      Vec q = oracle::random_vector(rng, n, -3.1, 3.1), qd = oracle::random_vector(rng, n, -2, 2);
      Vec sg = oracle::random_vector(rng, n, -2, 2), sgd = oracle::random_vector(rng, n, -5, 5);
      Vec qdd = oracle::random_vector(rng, n, -5, 5);
      Vec pi(p), Y(n * p), Ys(n * N), Yid(n * p);
      M.base_parameters(theta.data(), pi.data());
      M.regressor(q.data(), qd.data(), sg.data(), sgd.data(), Y.data());
      M.regressor_std(q.data(), qd.data(), sg.data(), sgd.data(), Ys.data());
      M.regressor_id(q.data(), qd.data(), qdd.data(), Yid.data());
      Vec tau = oracle::slotine_li_torque(R, q, qd, sg, sgd, theta);
      Vec tau_id = oracle::rnea(R, q, qd, qdd, theta);
      Vec Yo = oracle::regressor_std(R, q, qd, sg, sgd), Yo_id = oracle::regressor_std_id(R, q, qd, qdd);
      for (int i = 0; i < n; ++i) {
        double y = 0, ys = 0, yid = 0;
        for (int k = 0; k < p; ++k) y += Y[i * p + k] * pi[k], yid += Yid[i * p + k] * pi[k];
        for (int j = 0; j < N; ++j) ys += Ys[i * N + j] * theta[j];
        double s = dynreg::test::row_scale(Yo, theta, i, N), sid = dynreg::test::row_scale(Yo_id, theta, i, N);
        worst = std::max(worst, std::abs(y - tau[i]) / s);
        worst_std = std::max(worst_std, std::abs(ys - tau[i]) / s);
        worst_id = std::max(worst_id, std::abs(yid - tau_id[i]) / sid);
      }
    }
    INFO(M.name << ": worst relative errors Y pi " << worst << ", Y_std theta " << worst_std << ", Y_id pi " << worst_id);
    CHECK(worst <= 1e-10);
    CHECK(worst_std <= 1e-10);
    CHECK(worst_id <= 1e-10);
  }
}

TEST_CASE("generated B, C, g and kinematics equal the numeric oracle", "[generator][oracle]") {
  for (const auto& c : cases()) {
    const RobotModel& M = c.model;
    oracle::Robot R = dynreg::test::oracle_robot(c.yaml);
    const int n = M.dof, p = M.num_base;
    std::mt19937_64 rng(7);
    double eB = 0, eC = 0, eg = 0, ex = 0, eJ = 0, eJd = 0;
    for (int trial = 0; trial < 200; ++trial) {
      Vec theta = oracle::random_physical_parameters(R, rng);
      Vec q = oracle::random_vector(rng, n, -3.1, 3.1), qd = oracle::random_vector(rng, n, -2, 2);
      Vec v = oracle::random_vector(rng, n, -1, 1);
      Vec pi(p), B(n * n), C(n * n), g(n), x(3), J(3 * n), Jdv(3);
      M.base_parameters(theta.data(), pi.data());
      M.mass_matrix(q.data(), pi.data(), B.data());
      M.coriolis_matrix(q.data(), qd.data(), pi.data(), C.data());
      M.gravity(q.data(), pi.data(), g.data());
      M.position(q.data(), x.data());
      M.jacobian(q.data(), J.data());
      M.jacobian_dot_times(q.data(), qd.data(), v.data(), Jdv.data());
      Vec Bo = oracle::mass_matrix(R, q, theta), Co = oracle::coriolis_christoffel(R, q, qd, theta);
      Vec go = oracle::gravity(R, q, theta), xo = oracle::position(R, q), Jo = oracle::jacobian(R, q);
      Vec Jdvo = oracle::jacobian_dot_times(R, q, qd, v);
      auto rel = [](const Vec& a, const Vec& b) {
        double d = 0;
        for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
        return d / std::max(max_abs(b), 1e-12);
      };
      eB = std::max(eB, rel(B, Bo)), eC = std::max(eC, rel(C, Co)), eg = std::max(eg, rel(g, go));
      ex = std::max(ex, rel(x, xo)), eJ = std::max(eJ, rel(J, Jo)), eJd = std::max(eJd, rel(Jdv, Jdvo));
    }
    INFO(M.name << ": B " << eB << " C " << eC << " g " << eg << " x " << ex << " J " << eJ << " Jdot v " << eJd);
    CHECK(eB <= 1e-10);
    CHECK(eC <= 1e-10);
    CHECK(eg <= 1e-10);
    CHECK(ex <= 1e-12);
    CHECK(eJ <= 1e-12);
    CHECK(eJd <= 1e-10);
  }
}

TEST_CASE("B is symmetric positive definite and Bdot - 2C is skew-symmetric", "[generator][properties]") {
  for (const auto& c : cases()) {
    const RobotModel& M = c.model;
    oracle::Robot R = dynreg::test::oracle_robot(c.yaml);
    const int n = M.dof, p = M.num_base;
    std::mt19937_64 rng(99);
    double worst_sym = 0, worst_skew = 0;
    for (int trial = 0; trial < 200; ++trial) {
      Vec theta = oracle::random_physical_parameters(R, rng);
      Vec q = oracle::random_vector(rng, n, -3.1, 3.1), qd = oracle::random_vector(rng, n, -2, 2);
      Vec pi(p), B(n * n), C(n * n);
      M.base_parameters(theta.data(), pi.data());
      M.mass_matrix(q.data(), pi.data(), B.data());
      M.coriolis_matrix(q.data(), qd.data(), pi.data(), C.data());
      double scale = max_abs(B);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) worst_sym = std::max(worst_sym, std::abs(B[i * n + j] - B[j * n + i]) / scale);
      CHECK(oracle::is_positive_definite(B, n));
      // Bdot along qd by a 4th-order central difference of the generated B.
      const double h = 1e-4;
      auto Bat = [&](double t) {
        Vec qq(n), out(n * n);
        for (int k = 0; k < n; ++k) qq[k] = q[k] + t * qd[k];
        M.mass_matrix(qq.data(), pi.data(), out.data());
        return out;
      };
      Vec b1 = Bat(h), b_1 = Bat(-h), b2 = Bat(2 * h), b_2 = Bat(-2 * h);
      double cs = max_abs(C) + scale;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto N_ = [&](int a, int b) {
            double Bd = (8 * (b1[a * n + b] - b_1[a * n + b]) - (b2[a * n + b] - b_2[a * n + b])) / (12 * h);
            return Bd - 2 * C[a * n + b];
          };
          worst_skew = std::max(worst_skew, std::abs(N_(i, j) + N_(j, i)) / cs);
        }
    }
    INFO(M.name << ": asymmetry of B " << worst_sym << ", (Bdot - 2C) + its transpose " << worst_skew);
    CHECK(worst_sym <= 1e-14);
    CHECK(worst_skew <= 1e-8);
  }
}
