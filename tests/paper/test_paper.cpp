// The paper's hand-written SMART-3 regressor against an independent first-principles model.
// Needs neither GiNaC nor the generated code (that comparison is test_paper_vs_generated.cpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "dynamics_reference.hpp"
#include "paper/smart3_paper.hpp"

using dynreg::paper::Form;
using dynreg::paper::Smart3Constants;
using dynreg::paper::smart3_base_parameters;
using dynreg::paper::smart3_errata;
using dynreg::paper::smart3_errata_count;
using dynreg::paper::smart3_regressor;
using dynreg::paper::testing::ArmData;
using dynreg::paper::testing::kPi;
using dynreg::paper::testing::reference_dynamics;

namespace {

// robots/smart3.yaml
const Smart3Constants kYaml{0.70, 100.0, 100.0, 60.0, 9.81};

struct State {
  double q[3], qd[3], sigma[3], sigmad[3];
};

struct Rng {
  std::mt19937_64 gen;
  explicit Rng(unsigned long long seed) : gen(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
};

State random_state(Rng& r, double vel_scale = 3.0) {
  State s{};
  for (int i = 0; i < 3; ++i) {
    s.q[i] = r.uniform(-kPi, kPi);
    s.qd[i] = r.uniform(-vel_scale, vel_scale);
    s.sigma[i] = r.uniform(-vel_scale, vel_scale);
    s.sigmad[i] = r.uniform(-3.0 * vel_scale, 3.0 * vel_scale);
  }
  return s;
}

// Random states plus the special ones: zero, q2 = +-pi/2, q3 in {0, +-pi}, large velocities.
std::vector<State> test_states(Rng& r, int n_random) {
  std::vector<State> v;
  v.push_back(State{});  // all zeros
  for (double q2 : {kPi / 2, -kPi / 2, 0.0})
    for (double q3 : {0.0, kPi, -kPi}) {
      State s = random_state(r);
      s.q[1] = q2;
      s.q[2] = q3;
      v.push_back(s);
      State z{};
      z.q[1] = q2;
      z.q[2] = q3;
      v.push_back(z);  // static configuration: only gravity
    }
  for (int i = 0; i < 20; ++i) v.push_back(random_state(r, 100.0));  // large velocities
  for (int i = 0; i < n_random; ++i) v.push_back(random_state(r));
  return v;
}

// Random standard parameters (not necessarily physical: the identity is linear in theta).
std::vector<double> random_theta(Rng& r) {
  std::vector<double> th(33);
  for (int i = 0; i < 30; ++i) th[i] = r.uniform(-2.0, 2.0);
  for (int i = 30; i < 33; ++i) th[i] = r.uniform(0.0, 2e-3);  // rotor inertias, kr^2*Im ~ 10
  return th;
}

Smart3Constants random_constants(Rng& r) {
  return Smart3Constants{r.uniform(0.2, 1.5), r.uniform(20.0, 150.0), r.uniform(20.0, 150.0), r.uniform(20.0, 150.0),
                         r.uniform(1.0, 12.0)};
}

ArmData arm(const Smart3Constants& k, const std::vector<double>& th) {
  return ArmData{k.a2, k.kr1, k.kr2, k.kr3, k.g, th.data()};
}

struct Residual {
  double worst = 0.0;  // worst |Y pi - tau| / scale over the rows
};

// |(Y pi)_r - tau_r| relative to the size of the terms that make up row r.
double relative_residual(const double Y[48], const double pi[16], const double tau[3], int* worst_row = nullptr) {
  double worst = 0.0;
  for (int r = 0; r < 3; ++r) {
    double y = 0.0, mag = 1.0 + std::abs(tau[r]);
    for (int c = 0; c < 16; ++c) {
      y += Y[16 * r + c] * pi[c];
      mag += std::abs(Y[16 * r + c] * pi[c]);
    }
    const double e = std::abs(y - tau[r]) / mag;
    if (e > worst) {
      worst = e;
      if (worst_row) *worst_row = r + 1;
    }
  }
  return worst;
}

bool is_erratum(int row, int col) {
  for (int i = 0; i < smart3_errata_count; ++i)
    if (smart3_errata[i].row == row && smart3_errata[i].col == col) return true;
  return false;
}

}  // namespace

TEST_CASE("corrected paper regressor: Y pi(theta) = B sigmad + C sigma + g from the energies", "[paper]") {
  Rng rng(20260213);
  const std::vector<State> states = test_states(rng, 400);
  REQUIRE(states.size() >= 200);
  int checked = 0;
  for (std::size_t n = 0; n < states.size(); ++n) {
    const State& s = states[n];
    // Half of the states with the robot file's constants, half with random ones, so that no
    // constant is hidden in an entry.
    const Smart3Constants k = (n % 2 == 0) ? kYaml : random_constants(rng);
    const std::vector<double> th = random_theta(rng);
    double pi[16], Y[48];
    smart3_base_parameters(k, th.data(), pi);
    smart3_regressor(k, s.q, s.qd, s.sigma, s.sigmad, Y, Form::corrected);
    const auto ref = reference_dynamics(arm(k, th), s.q, s.qd, s.sigma, s.sigmad);
    int row = 0;
    const double e = relative_residual(Y, pi, ref.tau, &row);
    INFO("state " << n << " q = (" << s.q[0] << ", " << s.q[1] << ", " << s.q[2] << ") row " << row);
    REQUIRE(e < 1e-11);
    ++checked;
  }
  CHECK(checked == static_cast<int>(states.size()));
}

TEST_CASE("the default form is the corrected one", "[paper]") {
  Rng rng(7);
  for (int n = 0; n < 50; ++n) {
    const State s = random_state(rng);
    double Yd[48], Yc[48];
    smart3_regressor(kYaml, s.q, s.qd, s.sigma, s.sigmad, Yd);
    smart3_regressor(kYaml, s.q, s.qd, s.sigma, s.sigmad, Yc, Form::corrected);
    REQUIRE(std::memcmp(Yd, Yc, sizeof Yd) == 0);
  }
}

TEST_CASE("as printed, the regressor fails the identity, and each erratum alone breaks it", "[paper][errata]") {
  Rng rng(4242);
  const int N = 300;
  std::vector<int> broken(smart3_errata_count, 0);
  int printed_broken = 0;
  for (int n = 0; n < N; ++n) {
    const State s = random_state(rng);
    const std::vector<double> th = random_theta(rng);
    double pi[16], Yc[48], Yp[48];
    smart3_base_parameters(kYaml, th.data(), pi);
    smart3_regressor(kYaml, s.q, s.qd, s.sigma, s.sigmad, Yc, Form::corrected);
    smart3_regressor(kYaml, s.q, s.qd, s.sigma, s.sigmad, Yp, Form::as_printed);
    const auto ref = reference_dynamics(arm(kYaml, th), s.q, s.qd, s.sigma, s.sigmad);
    REQUIRE(relative_residual(Yc, pi, ref.tau) < 1e-11);
    if (relative_residual(Yp, pi, ref.tau) > 1e-6) ++printed_broken;
    for (int e = 0; e < smart3_errata_count; ++e) {
      double Y1[48];
      std::memcpy(Y1, Yc, sizeof Y1);
      const int idx = 16 * (smart3_errata[e].row - 1) + (smart3_errata[e].col - 1);
      Y1[idx] = Yp[idx];  // only this entry as printed
      if (relative_residual(Y1, pi, ref.tau) > 1e-6) ++broken[e];
    }
  }
  CHECK(printed_broken > 0.95 * N);
  for (int e = 0; e < smart3_errata_count; ++e) {
    INFO("erratum Y" << smart3_errata[e].row << "," << smart3_errata[e].col);
    CHECK(broken[e] > 0.9 * N);
  }
}

TEST_CASE("as printed differs from corrected at exactly the errata entries", "[paper][errata]") {
  Rng rng(99);
  const std::vector<State> states = test_states(rng, 300);
  std::set<std::pair<int, int>> differs;
  for (const State& s : states) {
    double Yc[48], Yp[48];
    smart3_regressor(kYaml, s.q, s.qd, s.sigma, s.sigmad, Yc, Form::corrected);
    smart3_regressor(kYaml, s.q, s.qd, s.sigma, s.sigmad, Yp, Form::as_printed);
    for (int r = 1; r <= 3; ++r)
      for (int c = 1; c <= 16; ++c) {
        const int i = 16 * (r - 1) + (c - 1);
        if (!is_erratum(r, c)) {
          INFO("Y" << r << "," << c);
          REQUIRE(Yp[i] == Yc[i]);
        } else if (std::abs(Yp[i] - Yc[i]) > 1e-9 * (1.0 + std::abs(Yc[i]))) {
          differs.insert({r, c});
        }
      }
  }
  std::set<std::pair<int, int>> table;
  for (int e = 0; e < smart3_errata_count; ++e) table.insert({smart3_errata[e].row, smart3_errata[e].col});
  CHECK(differs == table);
}

TEST_CASE("errata table is well formed", "[paper][errata]") {
  REQUIRE(smart3_errata_count > 0);
  std::set<std::pair<int, int>> seen;
  for (int e = 0; e < smart3_errata_count; ++e) {
    const auto& x = smart3_errata[e];
    INFO("erratum " << e);
    CHECK(x.row >= 1);
    CHECK(x.row <= 3);
    CHECK(x.col >= 1);
    CHECK(x.col <= 16);
    CHECK(seen.insert({x.row, x.col}).second);  // no entry twice
    REQUIRE(x.as_printed != nullptr);
    REQUIRE(x.corrected != nullptr);
    REQUIRE(x.evidence != nullptr);
    CHECK(std::string(x.as_printed) != std::string(x.corrected));
    CHECK(std::strlen(x.evidence) > 40);
    CHECK(x.evidence[0] == '[');  // classification: printed error vs OCR
  }
  // sorted by (row, col), as in docs/errata.md
  for (int e = 1; e < smart3_errata_count; ++e) {
    const auto& a = smart3_errata[e - 1];
    const auto& b = smart3_errata[e];
    CHECK((a.row < b.row || (a.row == b.row && a.col < b.col)));
  }
}

TEST_CASE("every term has one of the shapes sigmad*f(q), sigma*qd*f(q), g*f(q)", "[paper]") {
  // Y(q, a qd, b sigma, c sigmad; d g) = c Y(q, 0, 0, sigmad; 0) + a b Y(q, qd, sigma, 0; 0) + d Y(q, 0, 0, 0; g)
  Rng rng(31337);
  for (Form form : {Form::corrected, Form::as_printed}) {
    for (int n = 0; n < 200; ++n) {
      const State s = random_state(rng);
      const double a = rng.uniform(-3, 3), b = rng.uniform(-3, 3), c = rng.uniform(-3, 3), d = rng.uniform(0.1, 3);
      const double zero[3] = {0, 0, 0};
      Smart3Constants k0 = kYaml, kd = kYaml;
      k0.g = 0.0;
      kd.g = d * kYaml.g;
      double qd[3], sg[3], sd[3];
      for (int i = 0; i < 3; ++i) {
        qd[i] = a * s.qd[i];
        sg[i] = b * s.sigma[i];
        sd[i] = c * s.sigmad[i];
      }
      double Y[48], YB[48], YC[48], Yg[48];
      smart3_regressor(kd, s.q, qd, sg, sd, Y, form);
      smart3_regressor(k0, s.q, zero, zero, s.sigmad, YB, form);
      smart3_regressor(k0, s.q, s.qd, s.sigma, zero, YC, form);
      smart3_regressor(kYaml, s.q, zero, zero, zero, Yg, form);
      for (int i = 0; i < 48; ++i) {
        const double expect = c * YB[i] + a * b * YC[i] + d * Yg[i];
        INFO("entry " << i / 16 + 1 << "," << i % 16 + 1);
        REQUIRE(Y[i] == Approx(expect).margin(1e-10));
      }
    }
  }
}

namespace {
// B, C (with g = 0) and g of the model defined by a regressor and pi.
void model_from_regressor(const Smart3Constants& k, Form form, const double q[3], const double qd[3],
                          const double pi[16], double B[3][3], double C[3][3], double g[3]) {
  Smart3Constants k0 = k;
  k0.g = 0.0;
  const double zero[3] = {0, 0, 0};
  double Y[48];
  for (int j = 0; j < 3; ++j) {
    double e[3] = {0, 0, 0};
    e[j] = 1;
    smart3_regressor(k0, q, zero, zero, e, Y, form);
    for (int i = 0; i < 3; ++i) {
      B[i][j] = 0;
      for (int c = 0; c < 16; ++c) B[i][j] += Y[16 * i + c] * pi[c];
    }
    smart3_regressor(k0, q, qd, e, zero, Y, form);
    for (int i = 0; i < 3; ++i) {
      C[i][j] = 0;
      for (int c = 0; c < 16; ++c) C[i][j] += Y[16 * i + c] * pi[c];
    }
  }
  smart3_regressor(k, q, zero, zero, zero, Y, form);
  for (int i = 0; i < 3; ++i) {
    g[i] = 0;
    for (int c = 0; c < 16; ++c) g[i] += Y[16 * i + c] * pi[c];
  }
}
}  // namespace

TEST_CASE("corrected: B symmetric and Bdot - 2C skew, as printed: B not symmetric", "[paper]") {
  Rng rng(5150);
  int printed_asymmetric = 0;
  const int N = 200;
  for (int n = 0; n < N; ++n) {
    const State s = random_state(rng);
    const std::vector<double> th = random_theta(rng);
    double pi[16];
    smart3_base_parameters(kYaml, th.data(), pi);
    double B[3][3], C[3][3], g[3];
    model_from_regressor(kYaml, Form::corrected, s.q, s.qd, pi, B, C, g);
    double Bp[3][3], Bm[3][3], Cx[3][3], gx[3];
    const double h = 1e-6;
    double qp[3], qm[3];
    for (int i = 0; i < 3; ++i) {
      qp[i] = s.q[i] + h * s.qd[i];
      qm[i] = s.q[i] - h * s.qd[i];
    }
    model_from_regressor(kYaml, Form::corrected, qp, s.qd, pi, Bp, Cx, gx);
    model_from_regressor(kYaml, Form::corrected, qm, s.qd, pi, Bm, Cx, gx);
    double scale = 1.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) scale = std::max({scale, std::abs(B[i][j]), std::abs(C[i][j])});
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        REQUIRE(std::abs(B[i][j] - B[j][i]) <= 1e-12 * scale);
        const double Nij = (Bp[i][j] - Bm[i][j]) / (2 * h) - 2 * C[i][j];
        const double Nji = (Bp[j][i] - Bm[j][i]) / (2 * h) - 2 * C[j][i];
        REQUIRE(std::abs(Nij + Nji) <= 1e-6 * scale);
      }
    double Bq[3][3], Cq[3][3], gq[3];
    model_from_regressor(kYaml, Form::as_printed, s.q, s.qd, pi, Bq, Cq, gq);
    if (std::abs(Bq[0][1] - Bq[1][0]) > 1e-9 * scale && std::abs(Bq[1][2] - Bq[2][1]) > 1e-9 * scale)
      ++printed_asymmetric;  // errata (2,4) and (3,16)
  }
  CHECK(printed_asymmetric > 0.9 * N);
}

TEST_CASE("pi(theta) keeps exactly the standard parameters the dynamics depend on", "[paper]") {
  // theta_j moves tau (independent model) <=> theta_j moves pi.
  Rng rng(1234);
  std::vector<State> states;
  for (int n = 0; n < 10; ++n) states.push_back(random_state(rng));
  for (int j = 0; j < 33; ++j) {
    std::vector<double> th(33, 0.0);
    th[j] = 1.0;
    double pi[16];
    smart3_base_parameters(kYaml, th.data(), pi);
    double pinorm = 0.0;
    for (double p : pi) pinorm += std::abs(p);
    double taunorm = 0.0;
    for (const State& s : states) {
      const auto ref = reference_dynamics(arm(kYaml, th), s.q, s.qd, s.sigma, s.sigmad);
      for (double t : ref.tau) taunorm += std::abs(t);
    }
    INFO("theta index " << j);
    CHECK((pinorm > 0.0) == (taunorm > 1e-9));
  }
}

TEST_CASE("pi(theta) is linear and uses the constants as declared", "[paper]") {
  Rng rng(77);
  for (int n = 0; n < 100; ++n) {
    const Smart3Constants k = random_constants(rng);
    const std::vector<double> t1 = random_theta(rng), t2 = random_theta(rng);
    const double a = rng.uniform(-2, 2), b = rng.uniform(-2, 2);
    std::vector<double> t3(33);
    for (int i = 0; i < 33; ++i) t3[i] = a * t1[i] + b * t2[i];
    double p1[16], p2[16], p3[16];
    smart3_base_parameters(k, t1.data(), p1);
    smart3_base_parameters(k, t2.data(), p2);
    smart3_base_parameters(k, t3.data(), p3);
    for (int i = 0; i < 16; ++i) REQUIRE(p3[i] == Approx(a * p1[i] + b * p2[i]).margin(1e-9));
  }
  // The only constants in pi are a2 (pi1..pi5), kr1 (pi1) and kr2 (pi5): a unit m3 gives
  // a2^2, a2, -a2^2, 0, a2^2 in pi1..pi5; unit Im1, Im2 give kr1^2, kr2^2.
  std::vector<double> th(33, 0.0);
  th[20] = 1.0;  // m3
  double p[16];
  smart3_base_parameters(kYaml, th.data(), p);
  const double a2 = kYaml.a2;
  CHECK(p[0] == Approx(a2 * a2));
  CHECK(p[1] == Approx(a2));
  CHECK(p[2] == Approx(-a2 * a2));
  CHECK(p[3] == 0.0);
  CHECK(p[4] == Approx(a2 * a2));
  for (int i = 5; i < 16; ++i) CHECK(p[i] == 0.0);
  th.assign(33, 0.0);
  th[30] = 1.0;  // Im1
  th[31] = 2.0;  // Im2
  smart3_base_parameters(kYaml, th.data(), p);
  CHECK(p[0] == Approx(kYaml.kr1 * kYaml.kr1));
  CHECK(p[4] == Approx(2.0 * kYaml.kr2 * kYaml.kr2));
  CHECK(p[15] == 0.0);
}

TEST_CASE("the independent model: a3 enters only the kinematics", "[paper]") {
  Rng rng(8);
  for (int n = 0; n < 50; ++n) {
    const State s = random_state(rng);
    const std::vector<double> th = random_theta(rng);
    ArmData d1 = arm(kYaml, th), d2 = d1;
    d2.a3 = rng.uniform(0.1, 2.0);
    const auto r1 = reference_dynamics(d1, s.q, s.qd, s.sigma, s.sigmad);
    const auto r2 = reference_dynamics(d2, s.q, s.qd, s.sigma, s.sigmad);
    for (int i = 0; i < 3; ++i) REQUIRE(r1.tau[i] == Approx(r2.tau[i]).margin(1e-9));
  }
}
