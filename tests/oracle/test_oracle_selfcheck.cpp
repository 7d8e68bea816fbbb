// Self-checks of the numeric oracle (numeric_dynamics.hpp). The oracle is what every other test
// trusts, so it is checked three ways:
//   * against closed-form, hand-derived dynamics (pendulum, planar 2R, a gyroscopic rotor case);
//   * its two independent paths against each other: recursive Newton-Euler vs. the energy path
//     (polarized T, complex-step Christoffel C and g), on the SMART-3-like arm, the Puma 560, a
//     Stanford-like arm and many random DH robots;
//   * structural identities any correct model satisfies: B symmetric positive definite,
//     Bdot - 2C skew-symmetric, power balance dE/dt = qd^T tau, own_frame/previous_frame
//     descriptions of one body giving the same dynamics, complex step vs. finite differences.
// All random numbers come from fixed seeds through oracle::uniform, so runs are reproducible.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "numeric_dynamics.hpp"

using oracle::Robot;
using oracle::Vec;
namespace robots = oracle::robots;
constexpr double kPi = robots::kPi;

namespace {

// ---- small dense helpers (row-major) ---------------------------------------------------------
double max_abs(const Vec& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
Vec matvec(const Vec& A, const Vec& x) {
  const std::size_t n = x.size(), rows = A.size() / n;
  Vec y(rows, 0.0);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < n; ++j) y[i] += A[i * n + j] * x[j];
  return y;
}
Vec axpy(double a, const Vec& x, const Vec& y) {  // a x + y
  Vec z(y);
  for (std::size_t i = 0; i < z.size(); ++i) z[i] += a * x[i];
  return z;
}
Vec sub(const Vec& a, const Vec& b) { return axpy(-1.0, b, a); }
double dotv(const Vec& a, const Vec& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}
// Infinity norm of a square matrix (max row sum).
double mat_norm_inf(const Vec& A, std::size_t n) {
  double m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0.0;
    for (std::size_t j = 0; j < n; ++j) s += std::abs(A[i * n + j]);
    m = std::max(m, s);
  }
  return m;
}
std::string show(const Vec& v) {
  std::ostringstream os;
  os.precision(17);
  os << "[";
  for (std::size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  os << "]";
  return os.str();
}

// A random configuration: revolute joints in [-pi, pi], prismatic in [0.3, 1.2] m.
Vec random_q(const Robot& r, std::mt19937_64& rng) {
  Vec q(r.joints.size());
  for (std::size_t i = 0; i < q.size(); ++i)
    q[i] = r.joints[i].prismatic ? oracle::uniform(rng, 0.3, 1.2) : oracle::uniform(rng, -kPi, kPi);
  return q;
}

// A random DH robot: 1..6 joints, random geometry, offsets, joint types, rotors (gear ratios of
// both signs), gravity direction and reference point. Exercises every branch of the model.
Robot random_robot(std::mt19937_64& rng) {
  Robot r;
  const int n = 1 + static_cast<int>(oracle::uniform(rng, 0.0, 6.0));
  r.reference_previous_frame = oracle::uniform(rng, 0.0, 1.0) < 0.5;
  for (int i = 0; i < n; ++i) {
    oracle::Joint j;
    j.prismatic = !r.reference_previous_frame && oracle::uniform(rng, 0.0, 1.0) < 0.3;
    j.a = oracle::uniform(rng, -0.6, 0.6);
    j.alpha = oracle::uniform(rng, -kPi, kPi);
    j.d = oracle::uniform(rng, -0.4, 0.4);
    j.theta_offset = oracle::uniform(rng, -kPi, kPi);
    j.has_rotor = oracle::uniform(rng, 0.0, 1.0) < 0.6;
    j.gear_ratio = oracle::uniform(rng, 5.0, 150.0) * (oracle::uniform(rng, 0.0, 1.0) < 0.2 ? -1.0 : 1.0);
    r.joints.push_back(j);
  }
  const double gdir[3] = {oracle::standard_normal(rng), oracle::standard_normal(rng), oracle::standard_normal(rng)};
  const double gn = std::sqrt(gdir[0] * gdir[0] + gdir[1] * gdir[1] + gdir[2] * gdir[2]);
  for (int a = 0; a < 3; ++a) r.gravity[a] = 9.81 * gdir[a] / gn;
  return r;
}

Robot stanford_with_rotors() {
  Robot r = robots::stanford_like();
  const double k[6] = {80, -60, 40, 50, 30, 20};  // rotor on the prismatic joint too (ball screw)
  for (int i = 0; i < 6; ++i) {
    r.joints[i].has_rotor = true;
    r.joints[i].gear_ratio = k[i];
  }
  r.joints[1].theta_offset = 0.3;  // a non-zero revolute offset
  r.joints[2].d = 0.05;            // a non-zero prismatic offset
  return r;
}

// Max |rnea - (B qdd + C qd + g)| relative to |B| |qdd| + |C| |qd| + |g|, the size of the terms
// whose sum is compared (so cancellation in tau cannot inflate the relative error).
double rnea_vs_energy(const Robot& r, const Vec& q, const Vec& qd, const Vec& qdd, const Vec& theta) {
  const std::size_t n = q.size();
  const Vec B = oracle::mass_matrix(r, q, theta);
  const Vec C = oracle::coriolis_christoffel(r, q, qd, theta);
  const Vec g = oracle::gravity(r, q, theta);
  const Vec tau_e = axpy(1.0, matvec(B, qdd), axpy(1.0, matvec(C, qd), g));
  const Vec tau_n = oracle::rnea(r, q, qd, qdd, theta);
  const double scale = mat_norm_inf(B, n) * max_abs(qdd) + mat_norm_inf(C, n) * max_abs(qd) + max_abs(g);
  return max_abs(sub(tau_n, tau_e)) / scale;
}

struct NamedRobot {
  const char* name;
  Robot robot;
};
std::vector<NamedRobot> reference_robots() {
  return {{"smart3_like", robots::smart3_like()},
          {"puma560", robots::puma560()},
          {"stanford_like", robots::stanford_like()},
          {"stanford_with_rotors", stanford_with_rotors()}};
}

constexpr double kRelTol = 1e-12;

}  // namespace

// ------------------------------------------------------------------------------------------------
// (5) Hand-computed cases.

TEST_CASE("pendulum with a point mass: B = m l^2, g = m g l cos q", "[oracle][hand]") {
  // 1 link, DH a = l, alpha = 0; the point mass sits at the origin of frame 1 (the link's tip);
  // gravity (0, -g, 0) so the height is y = l sin q, U = m g l sin q.
  const double l = 0.75, m = 2.5, g = 9.81;
  Robot r;
  r.joints = {{false, l, 0.0, 0.0, 0.0, false, 1.0}};
  r.gravity[0] = 0.0, r.gravity[1] = -g, r.gravity[2] = 0.0;

  SECTION("own_frame: mass at the reference point, h = 0, I = 0") {
    r.reference_previous_frame = false;
    const Vec theta = {m, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    for (double q : {-2.0, -0.4, 0.0, 0.9, 2.7}) {
      CHECK(oracle::mass_matrix(r, {q}, theta)[0] == Approx(m * l * l).epsilon(1e-14));
      CHECK(oracle::gravity(r, {q}, theta)[0] == Approx(m * g * l * std::cos(q)).epsilon(1e-13).margin(1e-13));
      CHECK(oracle::coriolis_christoffel(r, {q}, {1.3}, theta)[0] == Approx(0.0).margin(1e-14));
      const double qd = 1.7, qdd = -0.8;
      CHECK(oracle::rnea(r, {q}, {qd}, {qdd}, theta)[0] ==
            Approx(m * l * l * qdd + m * g * l * std::cos(q)).epsilon(1e-13));
      CHECK(oracle::kinetic_energy(r, {q}, {qd}, theta) == Approx(0.5 * m * l * l * qd * qd).epsilon(1e-14));
      CHECK(oracle::potential_energy(r, {q}, theta) == Approx(m * g * l * std::sin(q)).epsilon(1e-13).margin(1e-13));
      const Vec p = oracle::position(r, {q});
      CHECK(p[0] == Approx(l * std::cos(q)).margin(1e-15));
      CHECK(p[1] == Approx(l * std::sin(q)).margin(1e-15));
      CHECK(p[2] == Approx(0.0).margin(1e-15));
      const Vec J = oracle::jacobian(r, {q});
      CHECK(J[0] == Approx(-l * std::sin(q)).margin(1e-15));
      CHECK(J[1] == Approx(l * std::cos(q)).margin(1e-15));
      CHECK(J[2] == Approx(0.0).margin(1e-15));
    }
  }
  SECTION("previous_frame: same mass seen from the joint axis, h = (m l, 0, 0)") {
    // About the origin of frame 0, in frame-1 axes, the point (l, 0, 0) has Ixx = 0,
    // Iyy = Izz = m l^2 and no products of inertia.
    r.reference_previous_frame = true;
    const Vec theta = {m, m * l, 0, 0, 0, 0, 0, m * l * l, 0, m * l * l};
    for (double q : {-2.0, 0.0, 0.9}) {
      CHECK(oracle::mass_matrix(r, {q}, theta)[0] == Approx(m * l * l).epsilon(1e-14));
      CHECK(oracle::gravity(r, {q}, theta)[0] == Approx(m * g * l * std::cos(q)).epsilon(1e-13).margin(1e-13));
      CHECK(oracle::rnea(r, {q}, {0.6}, {1.1}, theta)[0] ==
            Approx(m * l * l * 1.1 + m * g * l * std::cos(q)).epsilon(1e-13));
    }
  }
  SECTION("with a rotor on the base: B = m l^2 + k^2 Im") {
    r.joints[0].has_rotor = true;
    r.joints[0].gear_ratio = 50.0;
    const double Im = 2e-4;
    const Vec theta = {m, 0, 0, 0, 0, 0, 0, 0, 0, 0, Im};
    REQUIRE(oracle::num_std(r) == 11);
    const double q = 0.4, qd = -1.2, qdd = 2.0, B = m * l * l + 2500.0 * Im;
    CHECK(oracle::mass_matrix(r, {q}, theta)[0] == Approx(B).epsilon(1e-14));
    CHECK(oracle::rnea(r, {q}, {qd}, {qdd}, theta)[0] == Approx(B * qdd + m * g * l * std::cos(q)).epsilon(1e-13));
    CHECK(oracle::slotine_li_torque(r, {q}, {qd}, {0.3}, {-0.7}, theta)[0] ==
          Approx(B * -0.7 + m * g * l * std::cos(q)).epsilon(1e-13));
  }
}

TEST_CASE("planar 2R with point masses at the link tips: textbook B, C, g", "[oracle][hand]") {
  // Both alpha = 0, point masses m1, m2 at the origins of frames 1 and 2 (own_frame, h = I = 0),
  // gravity (0, -g, 0). Rotor 1 on the base, rotor 2 on link 1 (z1 = z0, so z1.w1 = qd1).
  const double l1 = 0.6, l2 = 0.45, m1 = 3.0, m2 = 1.8, g = 9.81;
  const double k1 = 40.0, k2 = 25.0, Im1 = 3e-4, Im2 = 1e-4;
  Robot r;
  r.joints = {{false, l1, 0.0, 0.0, 0.0, true, k1}, {false, l2, 0.0, 0.0, 0.0, true, k2}};
  r.gravity[0] = 0.0, r.gravity[1] = -g, r.gravity[2] = 0.0;
  Vec theta(22, 0.0);
  theta[0] = m1;
  theta[10] = m2;
  theta[20] = Im1;
  theta[21] = Im2;

  std::mt19937_64 rng(12);
  for (int s = 0; s < 20; ++s) {
    const Vec q = oracle::random_vector(rng, 2, -kPi, kPi), qd = oracle::random_vector(rng, 2, -2, 2),
              qdd = oracle::random_vector(rng, 2, -5, 5);
    const double c1 = std::cos(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]), c12 = std::cos(q[0] + q[1]),
                 s1 = std::sin(q[0]), s12 = std::sin(q[0] + q[1]);
    // Textbook point-mass arm, plus k1^2 Im1 on B11 and the rotor-2 energy
    // Im2 k2 qd2 qd1 + 1/2 Im2 k2^2 qd2^2 on B12 and B22.
    const Vec B = {m1 * l1 * l1 + m2 * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * c2) + k1 * k1 * Im1,
                   m2 * (l2 * l2 + l1 * l2 * c2) + Im2 * k2, m2 * (l2 * l2 + l1 * l2 * c2) + Im2 * k2,
                   m2 * l2 * l2 + k2 * k2 * Im2};
    const double h = -m2 * l1 * l2 * s2;
    const Vec C = {h * qd[1], h * (qd[0] + qd[1]), -h * qd[0], 0.0};
    const Vec G = {(m1 + m2) * g * l1 * c1 + m2 * g * l2 * c12, m2 * g * l2 * c12};
    const Vec Bo = oracle::mass_matrix(r, q, theta), Co = oracle::coriolis_christoffel(r, q, qd, theta),
              Go = oracle::gravity(r, q, theta);
    for (int e = 0; e < 4; ++e) {
      CHECK(Bo[e] == Approx(B[e]).epsilon(1e-13).margin(1e-13));
      CHECK(Co[e] == Approx(C[e]).epsilon(1e-12).margin(1e-13));
    }
    for (int e = 0; e < 2; ++e) CHECK(Go[e] == Approx(G[e]).epsilon(1e-13).margin(1e-12));
    const Vec tau = axpy(1.0, matvec(B, qdd), axpy(1.0, matvec(C, qd), G));
    const Vec tn = oracle::rnea(r, q, qd, qdd, theta);
    for (int e = 0; e < 2; ++e) CHECK(tn[e] == Approx(tau[e]).epsilon(1e-12).margin(1e-12));
    const Vec p = oracle::position(r, q);
    CHECK(p[0] == Approx(l1 * c1 + l2 * c12).margin(1e-15));
    CHECK(p[1] == Approx(l1 * s1 + l2 * s12).margin(1e-15));
    const Vec J = oracle::jacobian(r, q);  // 3 x 2
    CHECK(J[0] == Approx(-l1 * s1 - l2 * s12).margin(1e-15));
    CHECK(J[1] == Approx(-l2 * s12).margin(1e-15));
    CHECK(J[2] == Approx(l1 * c1 + l2 * c12).margin(1e-15));
    CHECK(J[3] == Approx(l2 * c12).margin(1e-15));
    CHECK(J[4] == Approx(0.0).margin(1e-15));
    CHECK(J[5] == Approx(0.0).margin(1e-15));
  }
}

TEST_CASE("rotor on a moving link: hand-derived gyroscopic coupling", "[oracle][hand][rotor]") {
  // Massless 3R with alpha1 = alpha2 = pi/2 and only rotor 3 (on link 2): z0 in frame 1 is
  // (0, 1, 0), z2 in frame 1 is (sin q2, -cos q2, 0), so z2.w2 = -qd1 cos q2 and the rotor's
  // energy is T = -a qd1 qd3 cos q2 + 1/2 Im k^2 qd3^2, a = Im k. Lagrange gives
  //   tau1 = -a qdd3 c2 + a qd2 qd3 s2,  tau2 = -a qd1 qd3 s2,
  //   tau3 = -a qdd1 c2 + a qd1 qd2 s2 + Im k^2 qdd3.
  // This is the term the SMART-3 geometry never excites (there z.w is constant).
  const double k = 70.0, Im = 4e-4, a = Im * k;
  Robot r;
  r.joints = {{false, 0.3, kPi / 2, 0.2, 0.0, false, 1.0},
              {false, 0.5, kPi / 2, 0.0, 0.0, false, 1.0},
              {false, 0.4, 0.0, 0.1, 0.0, true, k}};
  r.reference_previous_frame = true;
  Vec theta(31, 0.0);
  theta[30] = Im;
  std::mt19937_64 rng(3);
  for (int s = 0; s < 20; ++s) {
    const Vec q = oracle::random_vector(rng, 3, -kPi, kPi), qd = oracle::random_vector(rng, 3, -2, 2),
              qdd = oracle::random_vector(rng, 3, -5, 5);
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    const Vec expected = {-a * qdd[2] * c2 + a * qd[1] * qd[2] * s2, -a * qd[0] * qd[2] * s2,
                          -a * qdd[0] * c2 + a * qd[0] * qd[1] * s2 + Im * k * k * qdd[2]};
    const Vec tn = oracle::rnea(r, q, qd, qdd, theta);
    const Vec te = oracle::slotine_li_torque(r, q, qd, qd, qdd, theta);
    for (int e = 0; e < 3; ++e) {
      CHECK(tn[e] == Approx(expected[e]).epsilon(1e-12).margin(1e-14));
      CHECK(te[e] == Approx(expected[e]).epsilon(1e-12).margin(1e-14));
    }
  }
}

TEST_CASE("Puma 560 at q = 0: last origin at (a2 + a3, -d3, d4)", "[oracle][hand]") {
  const Robot r = robots::puma560();
  const Vec p = oracle::position(r, Vec(6, 0.0));
  CHECK(p[0] == Approx(0.4521).margin(1e-15));
  CHECK(p[1] == Approx(-0.15005).margin(1e-15));
  CHECK(p[2] == Approx(0.4318).margin(1e-15));
  const Vec T = oracle::transform(r, Vec(6, 0.0));
  CHECK(T[3] == p[0]);
  CHECK(T[15] == 1.0);
}

// ------------------------------------------------------------------------------------------------
// (1) The two independent paths agree.

TEST_CASE("rnea equals B qdd + C qd + g on the reference robots", "[oracle][rnea]") {
  for (const auto& nr : reference_robots()) {
    INFO("robot " << nr.name);
    std::mt19937_64 rng(2024);
    const Vec theta = oracle::random_physical_parameters(nr.robot, rng);
    double worst = 0.0;
    for (int s = 0; s < 200; ++s) {
      const std::size_t n = nr.robot.joints.size();
      const Vec q = random_q(nr.robot, rng), qd = oracle::random_vector(rng, n, -2, 2),
                qdd = oracle::random_vector(rng, n, -5, 5);
      worst = std::max(worst, rnea_vs_energy(nr.robot, q, qd, qdd, theta));
    }
    INFO("worst relative mismatch " << worst);
    CHECK(worst < kRelTol);
  }
}

TEST_CASE("rnea equals B qdd + C qd + g on random DH robots", "[oracle][rnea][random]") {
  std::mt19937_64 rng(77);
  for (int k = 0; k < 60; ++k) {
    const Robot r = random_robot(rng);
    const Vec theta = oracle::random_physical_parameters(r, rng);
    INFO("random robot " << k << ", n = " << r.joints.size()
                         << (r.reference_previous_frame ? ", previous_frame" : ", own_frame"));
    for (int s = 0; s < 10; ++s) {
      const std::size_t n = r.joints.size();
      const Vec q = random_q(r, rng), qd = oracle::random_vector(rng, n, -2, 2),
                qdd = oracle::random_vector(rng, n, -5, 5);
      const double e = rnea_vs_energy(r, q, qd, qdd, theta);
      INFO("q = " << show(q));
      CHECK(e < kRelTol);
    }
  }
}

TEST_CASE("the rnea/energy comparison is sharp: a 1e-6 error in any parameter is caught",
          "[oracle][rnea][negative]") {
  // Negative control: if one path had a parameter wrong by one part in a million, the comparison
  // above must fail by orders of magnitude. Checked for every parameter whose contribution to the
  // torque is at least 1e-3 of the compared terms' size (the others, e.g. most of link 1's, do
  // not act on the torque or act too weakly for a 1e-6 relative error to matter).
  for (const auto& nr : reference_robots()) {
    INFO("robot " << nr.name);
    const Robot& r = nr.robot;
    const std::size_t n = r.joints.size(), N = static_cast<std::size_t>(oracle::num_std(r));
    std::mt19937_64 rng(5);
    const Vec theta = oracle::random_physical_parameters(r, rng);
    struct State {
      Vec q, qd, qdd, Y, tau_energy;
      double scale;
    };
    std::vector<State> states;
    for (int s = 0; s < 4; ++s) {
      State st;
      st.q = random_q(r, rng);
      st.qd = oracle::random_vector(rng, n, -2, 2);
      st.qdd = oracle::random_vector(rng, n, -5, 5);
      st.Y = oracle::regressor_std_id(r, st.q, st.qd, st.qdd);
      const Vec B = oracle::mass_matrix(r, st.q, theta);
      const Vec C = oracle::coriolis_christoffel(r, st.q, st.qd, theta);
      const Vec g = oracle::gravity(r, st.q, theta);
      st.tau_energy = axpy(1.0, matvec(B, st.qdd), axpy(1.0, matvec(C, st.qd), g));
      st.scale = mat_norm_inf(B, n) * max_abs(st.qdd) + mat_norm_inf(C, n) * max_abs(st.qd) + max_abs(g);
      states.push_back(st);
    }
    int checked = 0;
    for (std::size_t c = 0; c < N; ++c) {
      const double delta = 1e-6 * (std::abs(theta[c]) + 1e-3);
      Vec wrong = theta;
      wrong[c] += delta;
      double contribution = 0.0, mismatch = 0.0;
      for (const State& st : states) {
        double col = 0.0;
        for (std::size_t i = 0; i < n; ++i) col = std::max(col, std::abs(st.Y[i * N + c]));
        contribution = std::max(contribution, col * (std::abs(theta[c]) + 1e-3) / st.scale);
        mismatch = std::max(mismatch, max_abs(sub(oracle::rnea(r, st.q, st.qd, st.qdd, wrong), st.tau_energy)) / st.scale);
      }
      if (contribution < 1e-3) continue;
      ++checked;
      INFO("parameter " << oracle::parameter_names(r)[c] << ": contribution " << contribution << ", mismatch " << mismatch);
      CHECK(mismatch > 100 * kRelTol);
    }
    INFO("parameters checked: " << checked << " of " << N);
    CHECK(checked >= static_cast<int>(N) / 3);
  }
}

// ------------------------------------------------------------------------------------------------
// (2), (3), (4) Structural identities.

TEST_CASE("B is symmetric positive definite and T = 1/2 qd^T B qd", "[oracle][structure]") {
  std::vector<NamedRobot> rs = reference_robots();
  std::mt19937_64 rr(8);
  for (int k = 0; k < 20; ++k) rs.push_back({"random", random_robot(rr)});
  std::mt19937_64 rng(9);
  for (const auto& nr : rs) {
    INFO("robot " << nr.name);
    const std::size_t n = nr.robot.joints.size();
    const Vec theta = oracle::random_physical_parameters(nr.robot, rng);
    for (int s = 0; s < 20; ++s) {
      const Vec q = random_q(nr.robot, rng), qd = oracle::random_vector(rng, n, -2, 2);
      const Vec B = oracle::mass_matrix(nr.robot, q, theta);
      const double nb = mat_norm_inf(B, n);
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < i; ++j) CHECK(std::abs(B[i * n + j] - B[j * n + i]) <= 1e-15 * nb);
      CHECK(oracle::is_positive_definite(B, n));
      CHECK(oracle::kinetic_energy(nr.robot, q, qd, theta) == Approx(0.5 * dotv(qd, matvec(B, qd))).epsilon(1e-12));
      CHECK(oracle::kinetic_energy(nr.robot, q, qd, theta) > 0.0);
    }
  }
}

TEST_CASE("Bdot - 2C is skew-symmetric (Bdot by complex step along qd)", "[oracle][structure]") {
  std::vector<NamedRobot> rs = reference_robots();
  std::mt19937_64 rr(18);
  for (int k = 0; k < 20; ++k) rs.push_back({"random", random_robot(rr)});
  std::mt19937_64 rng(19);
  for (const auto& nr : rs) {
    INFO("robot " << nr.name);
    const std::size_t n = nr.robot.joints.size();
    const Vec theta = oracle::random_physical_parameters(nr.robot, rng);
    for (int s = 0; s < 20; ++s) {
      const Vec q = random_q(nr.robot, rng), qd = oracle::random_vector(rng, n, -2, 2);
      const Vec Bd = oracle::mass_matrix_dot(nr.robot, q, qd, theta);
      const Vec C = oracle::coriolis_christoffel(nr.robot, q, qd, theta);
      const double scale = max_abs(Bd) + 2 * max_abs(C) + 1e-300;
      double worst = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
          const double Nij = Bd[i * n + j] - 2 * C[i * n + j], Nji = Bd[j * n + i] - 2 * C[j * n + i];
          worst = std::max(worst, std::abs(Nij + Nji) / scale);
        }
      CHECK(worst < kRelTol);
      // Bdot along qd must also equal sum_k dB/dq_k qd_k (a second, coordinate-wise path).
      Vec sum(n * n, 0.0);
      for (std::size_t k = 0; k < n; ++k)
        sum = axpy(qd[k], oracle::mass_matrix_partial(nr.robot, q, static_cast<int>(k), theta), sum);
      CHECK(max_abs(sub(sum, Bd)) <= kRelTol * (max_abs(Bd) + 1e-300) * 10);
    }
  }
}

TEST_CASE("power balance: with B qdd = -C qd - g, dE/dt = 0", "[oracle][structure][energy]") {
  // E = T + U: dE/dt = qd^T (B qdd + 1/2 Bdot qd) + qd^T g, which must vanish in free motion.
  std::vector<NamedRobot> rs = reference_robots();
  std::mt19937_64 rr(28);
  for (int k = 0; k < 20; ++k) rs.push_back({"random", random_robot(rr)});
  std::mt19937_64 rng(29);
  for (const auto& nr : rs) {
    INFO("robot " << nr.name);
    const Robot& r = nr.robot;
    const std::size_t n = r.joints.size();
    const Vec theta = oracle::random_physical_parameters(r, rng);
    for (int s = 0; s < 20; ++s) {
      const Vec q = random_q(r, rng), qd = oracle::random_vector(rng, n, -2, 2);
      const Vec B = oracle::mass_matrix(r, q, theta), C = oracle::coriolis_christoffel(r, q, qd, theta),
                g = oracle::gravity(r, q, theta), Bd = oracle::mass_matrix_dot(r, q, qd, theta);
      Vec rhs = axpy(1.0, matvec(C, qd), g);
      for (double& x : rhs) x = -x;
      const Vec qdd = oracle::solve_spd(B, rhs);
      const Vec Bqdd = matvec(B, qdd), Bdqd = matvec(Bd, qd);
      const double power = dotv(qd, Bqdd) + 0.5 * dotv(qd, Bdqd) + dotv(qd, g);
      double scale = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        scale += std::abs(qd[i]) * (std::abs(Bqdd[i]) + 0.5 * std::abs(Bdqd[i]) + std::abs(g[i]));
      CHECK(std::abs(power) <= kRelTol * scale);
      // forward_dynamics (rnea bias) must give the same free-motion acceleration.
      const Vec fd = oracle::forward_dynamics(r, q, qd, Vec(n, 0.0), theta);
      CHECK(max_abs(sub(fd, qdd)) <= 1e-10 * (max_abs(qdd) + 1.0));
    }
  }
}

TEST_CASE("simulated free motion conserves T + U (RK4 on forward_dynamics)", "[oracle][energy]") {
  // An end-to-end check on the functions a controller test uses as a plant: integrate
  // qdd = forward_dynamics(q, qd, 0) and watch kinetic_energy + potential_energy.
  for (const auto& nr : reference_robots()) {
    INFO("robot " << nr.name);
    const Robot& r = nr.robot;
    const std::size_t n = r.joints.size();
    std::mt19937_64 rng(31);
    const Vec theta = oracle::random_physical_parameters(r, rng);
    Vec q = random_q(r, rng), qd = oracle::random_vector(rng, n, -1, 1);
    for (std::size_t i = 0; i < n; ++i)
      if (r.joints[i].prismatic) q[i] = 0.8;  // stay well inside the stroke during 0.3 s
    const Vec zero(n, 0.0);
    auto energy = [&](const Vec& x, const Vec& v) {
      return oracle::kinetic_energy(r, x, v, theta) + oracle::potential_energy(r, x, theta);
    };
    const double E0 = energy(q, qd), T0 = oracle::kinetic_energy(r, q, qd, theta);
    const double dt = 1e-3;
    for (int step = 0; step < 300; ++step) {
      const Vec a1 = oracle::forward_dynamics(r, q, qd, zero, theta);
      const Vec q2 = axpy(dt / 2, qd, q), v2 = axpy(dt / 2, a1, qd);
      const Vec a2 = oracle::forward_dynamics(r, q2, v2, zero, theta);
      const Vec q3 = axpy(dt / 2, v2, q), v3 = axpy(dt / 2, a2, qd);
      const Vec a3 = oracle::forward_dynamics(r, q3, v3, zero, theta);
      const Vec q4 = axpy(dt, v3, q), v4 = axpy(dt, a3, qd);
      const Vec a4 = oracle::forward_dynamics(r, q4, v4, zero, theta);
      for (std::size_t i = 0; i < n; ++i) {
        q[i] += dt / 6 * (qd[i] + 2 * v2[i] + 2 * v3[i] + v4[i]);
        qd[i] += dt / 6 * (a1[i] + 2 * a2[i] + 2 * a3[i] + a4[i]);
      }
    }
    const double drift = std::abs(energy(q, qd) - E0);
    INFO("energy drift " << drift << " J, T0 = " << T0 << " J");
    CHECK(drift < 1e-7 * (T0 + std::abs(E0) + 1.0));
    // ...and a motion happened: a 10 % mistake in the plant would be far above that bound.
    CHECK(oracle::kinetic_energy(r, q, qd, theta) != Approx(T0).epsilon(1e-3));
  }
}

TEST_CASE("own_frame and previous_frame descriptions of the same bodies agree",
          "[oracle][structure][reference]") {
  // Re-express random own_frame parameters about the origin of frame i-1 (the centre of mass
  // moves by r_i = origin(i-1) -> origin(i) = (a, d sin alpha, d cos alpha) in frame-i axes) and
  // require identical B, g, C and rnea: this checks both reference-point branches of both paths.
  std::mt19937_64 rng(41);
  int robots_checked = 0;
  while (robots_checked < 15) {
    Robot own = random_robot(rng);
    own.reference_previous_frame = false;
    for (auto& j : own.joints) j.prismatic = false;
    Robot prev = own;
    prev.reference_previous_frame = true;
    const Vec th_own = oracle::random_physical_parameters(own, rng);
    Vec th_prev = th_own;
    for (std::size_t i = 0; i < own.joints.size(); ++i) {
      const double* t = th_own.data() + 10 * i;
      const double m = t[0];
      const std::array<double, 3> c = {t[1] / m, t[2] / m, t[3] / m};
      const double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
      const std::array<double, 9> I = {t[4], t[5], t[6], t[5], t[7], t[8], t[6], t[8], t[9]};
      std::array<double, 9> Ic;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) Ic[3 * a + b] = I[3 * a + b] - m * ((a == b ? cc : 0.0) - c[a] * c[b]);
      const auto& j = own.joints[i];
      const std::array<double, 3> c_prev = {c[0] + j.a, c[1] + j.d * std::sin(j.alpha), c[2] + j.d * std::cos(j.alpha)};
      const auto p = oracle::link_parameters_from_com(m, c_prev, Ic);
      std::copy(p.begin(), p.end(), th_prev.begin() + 10 * static_cast<long>(i));
    }
    REQUIRE(oracle::is_physically_consistent(prev, th_prev));
    const std::size_t n = own.joints.size();
    for (int s = 0; s < 10; ++s) {
      const Vec q = random_q(own, rng), qd = oracle::random_vector(rng, n, -2, 2),
                qdd = oracle::random_vector(rng, n, -5, 5);
      const Vec B1 = oracle::mass_matrix(own, q, th_own), B2 = oracle::mass_matrix(prev, q, th_prev);
      CHECK(max_abs(sub(B1, B2)) <= kRelTol * mat_norm_inf(B1, n));
      const Vec g1 = oracle::gravity(own, q, th_own), g2 = oracle::gravity(prev, q, th_prev);
      CHECK(max_abs(sub(g1, g2)) <= kRelTol * (max_abs(g1) + 1.0));
      const Vec C1 = oracle::coriolis_christoffel(own, q, qd, th_own), C2 = oracle::coriolis_christoffel(prev, q, qd, th_prev);
      CHECK(max_abs(sub(C1, C2)) <= kRelTol * (mat_norm_inf(C1, n) + mat_norm_inf(B1, n)));
      const Vec t1 = oracle::rnea(own, q, qd, qdd, th_own), t2 = oracle::rnea(prev, q, qd, qdd, th_prev);
      CHECK(max_abs(sub(t1, t2)) <= kRelTol * (mat_norm_inf(B1, n) * 5 + mat_norm_inf(C1, n) * 2 + max_abs(g1)));
    }
    ++robots_checked;
  }
}

// ------------------------------------------------------------------------------------------------
// The complex-step machinery against plain central differences (h = 1e-6): a complex step that
// went through a non-analytic operation would disagree grossly.

TEST_CASE("complex-step derivatives agree with central finite differences", "[oracle][derivatives]") {
  std::vector<NamedRobot> rs = reference_robots();
  std::mt19937_64 rr(51);
  for (int k = 0; k < 10; ++k) rs.push_back({"random", random_robot(rr)});
  std::mt19937_64 rng(52);
  const double h = 1e-6, tol = 1e-7;
  for (const auto& nr : rs) {
    INFO("robot " << nr.name);
    const Robot& r = nr.robot;
    const std::size_t n = r.joints.size();
    const Vec theta = oracle::random_physical_parameters(r, rng);
    for (int s = 0; s < 3; ++s) {
      const Vec q = random_q(r, rng), qd = oracle::random_vector(rng, n, -2, 2), v = oracle::random_vector(rng, n, -1, 1);
      const Vec g = oracle::gravity(r, q, theta);
      const Vec J = oracle::jacobian(r, q);
      const Vec Jg = oracle::detail::geometric_jacobian(r, q.data());
      CHECK(max_abs(sub(J, Jg)) <= 1e-14 * (max_abs(J) + 1.0));
      for (std::size_t k = 0; k < n; ++k) {
        Vec qp = q, qm = q;
        qp[k] += h;
        qm[k] -= h;
        const double gfd = (oracle::potential_energy(r, qp, theta) - oracle::potential_energy(r, qm, theta)) / (2 * h);
        CHECK(std::abs(gfd - g[k]) <= tol * (max_abs(g) + 1.0));
        const Vec dB = oracle::mass_matrix_partial(r, q, static_cast<int>(k), theta);
        Vec dBfd = sub(oracle::mass_matrix(r, qp, theta), oracle::mass_matrix(r, qm, theta));
        for (double& x : dBfd) x /= 2 * h;
        CHECK(max_abs(sub(dB, dBfd)) <= tol * mat_norm_inf(oracle::mass_matrix(r, q, theta), n));
        const Vec pp = oracle::position(r, qp), pm = oracle::position(r, qm);
        for (int a = 0; a < 3; ++a) CHECK(std::abs((pp[a] - pm[a]) / (2 * h) - J[a * n + k]) <= tol);
      }
      // Jdot v = d/dt (J v) along qd.
      const Vec Jdv = oracle::jacobian_dot_times(r, q, qd, v);
      const Vec Jp = oracle::jacobian(r, axpy(h, qd, q)), Jm = oracle::jacobian(r, axpy(-h, qd, q));
      const Vec fd = axpy(-1.0, matvec(Jm, v), matvec(Jp, v));
      for (int a = 0; a < 3; ++a) CHECK(std::abs(fd[a] / (2 * h) - Jdv[a]) <= tol * (max_abs(Jdv) + 1.0));
    }
  }
}

// ------------------------------------------------------------------------------------------------
// Regressors, forward dynamics, parameters, input checks.

TEST_CASE("standard regressors reproduce the torques", "[oracle][regressor]") {
  for (const auto& nr : reference_robots()) {
    INFO("robot " << nr.name);
    const Robot& r = nr.robot;
    const std::size_t n = r.joints.size();
    std::mt19937_64 rng(61);
    const Vec theta = oracle::random_physical_parameters(r, rng);
    for (int s = 0; s < 3; ++s) {
      const Vec q = random_q(r, rng), qd = oracle::random_vector(rng, n, -2, 2),
                sg = oracle::random_vector(rng, n, -2, 2), sgd = oracle::random_vector(rng, n, -5, 5);
      const Vec t = oracle::slotine_li_torque(r, q, qd, sg, sgd, theta);
      const Vec Y = oracle::regressor_std(r, q, qd, sg, sgd);
      CHECK(Y.size() == n * static_cast<std::size_t>(oracle::num_std(r)));
      CHECK(max_abs(sub(matvec(Y, theta), t)) <= kRelTol * 10 * (max_abs(t) + 1.0));
      const Vec ti = oracle::rnea(r, q, qd, sgd, theta);
      const Vec Yi = oracle::regressor_std_id(r, q, qd, sgd);
      CHECK(max_abs(sub(matvec(Yi, theta), ti)) <= kRelTol * 10 * (max_abs(ti) + 1.0));
      // With sigma = qd the Slotine-Li form is inverse dynamics.
      const Vec tsl = oracle::slotine_li_torque(r, q, qd, qd, sgd, theta);
      CHECK(max_abs(sub(tsl, ti)) <= kRelTol * 100 * (max_abs(ti) + 1.0));
    }
  }
}

TEST_CASE("forward_dynamics inverts rnea", "[oracle][forward]") {
  for (const auto& nr : reference_robots()) {
    INFO("robot " << nr.name);
    const Robot& r = nr.robot;
    const std::size_t n = r.joints.size();
    std::mt19937_64 rng(71);
    const Vec theta = oracle::random_physical_parameters(r, rng);
    for (int s = 0; s < 10; ++s) {
      const Vec q = random_q(r, rng), qd = oracle::random_vector(rng, n, -2, 2),
                tau = oracle::random_vector(rng, n, -50, 50);
      const Vec qdd = oracle::forward_dynamics(r, q, qd, tau, theta);
      CHECK(max_abs(sub(oracle::rnea(r, q, qd, qdd, theta), tau)) <= 1e-11 * 50);
    }
  }
}

TEST_CASE("random_physical_parameters: consistent, reproducible, correctly laid out", "[oracle][parameters]") {
  const Robot r = robots::smart3_like();
  REQUIRE(oracle::num_std(r) == 33);
  REQUIRE(oracle::num_std(robots::puma560()) == 60);
  REQUIRE(oracle::rotor_parameter_index(r, 2) == 32);
  const auto names = oracle::parameter_names(r);
  REQUIRE(names.size() == 33);
  CHECK(names[0] == "m1");
  CHECK(names[15] == "Ixy2");
  CHECK(names[29] == "Izz3");
  CHECK(names[30] == "Im1");
  CHECK(names[32] == "Im3");

  std::mt19937_64 a(1), b(1);
  const Vec ta = oracle::random_physical_parameters(r, a), tb = oracle::random_physical_parameters(r, b);
  CHECK(ta == tb);
  std::mt19937_64 rng(81);
  for (int k = 0; k < 200; ++k) {
    const Vec th = oracle::random_physical_parameters(r, rng);
    REQUIRE(oracle::is_physically_consistent(r, th));
    for (int i = 0; i < 3; ++i) {
      // Independently of the pseudo-inertia test: shift back to the centre of mass and check
      // I_com > 0 and S = tr(I_com)/2 E - I_com > 0 (strict triangle inequalities) by
      // Sylvester's leading minors.
      const double* t = th.data() + 10 * i;
      const double m = t[0], c[3] = {t[1] / m, t[2] / m, t[3] / m};
      const double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
      double I[9] = {t[4], t[5], t[6], t[5], t[7], t[8], t[6], t[8], t[9]};
      for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y) I[3 * x + y] -= m * ((x == y ? cc : 0.0) - c[x] * c[y]);
      auto minors_positive = [](const double* M) {
        const double d1 = M[0], d2 = M[0] * M[4] - M[1] * M[3];
        const double d3 = M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) +
                          M[2] * (M[3] * M[7] - M[4] * M[6]);
        return d1 > 0 && d2 > 0 && d3 > 0;
      };
      const double half_tr = 0.5 * (I[0] + I[4] + I[8]);
      double S[9];
      for (int e = 0; e < 9; ++e) S[e] = (e % 4 == 0 ? half_tr : 0.0) - I[e];
      CHECK(m > 0.0);
      CHECK(minors_positive(I));
      CHECK(minors_positive(S));
    }
    for (int e = 30; e < 33; ++e) CHECK(th[e] > 0.0);
  }
  // The consistency test can fail: a negative mass, and an inertia violating the triangle
  // inequality (Ixx > Iyy + Izz about the centre of mass), are rejected.
  Vec bad = ta;
  bad[0] = -bad[0];
  CHECK_FALSE(oracle::is_physically_consistent(r, bad));
  Vec tri(33, 0.0);
  for (int i = 0; i < 3; ++i) {
    tri[10 * i] = 1.0;
    tri[10 * i + 4] = 3.0, tri[10 * i + 7] = 1.0, tri[10 * i + 9] = 1.0;
  }
  tri[30] = tri[31] = tri[32] = 1e-4;
  CHECK_FALSE(oracle::is_physically_consistent(r, tri));
  tri[4] = tri[14] = tri[24] = 1.5;
  CHECK(oracle::is_physically_consistent(r, tri));
}

TEST_CASE("invalid inputs are rejected", "[oracle][errors]") {
  Robot r = robots::stanford_like();
  const Vec theta(static_cast<std::size_t>(oracle::num_std(r)), 1.0);
  CHECK_THROWS_AS(oracle::mass_matrix(r, Vec(5, 0.0), theta), std::invalid_argument);
  CHECK_THROWS_AS(oracle::mass_matrix(r, Vec(6, 0.0), Vec(59, 0.0)), std::invalid_argument);
  CHECK_THROWS_AS(oracle::rnea(r, Vec(6, 0.0), Vec(6, 0.0), Vec(3, 0.0), theta), std::invalid_argument);
  r.reference_previous_frame = true;  // joint 3 is prismatic
  CHECK_THROWS_AS(oracle::gravity(r, Vec(6, 0.0), theta), std::invalid_argument);
  CHECK_THROWS_AS(oracle::rnea(r, Vec(6, 0.0), Vec(6, 0.0), Vec(6, 0.0), theta), std::invalid_argument);
  CHECK_THROWS_AS(oracle::solve_spd({1.0, 2.0, 2.0, 1.0}, {1.0, 1.0}), std::runtime_error);
}
