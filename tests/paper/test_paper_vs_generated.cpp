// The generated SMART-3 regressor (generator output, generated/smart3/) against the paper's
// hand-written one (runtime/paper/). Built only when the target dynreg_smart3 exists.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "paper/smart3_paper.hpp"
#include "smart3/smart3.h"

using dynreg::paper::Form;
using dynreg::paper::Smart3Constants;

namespace {

constexpr double kPi = 3.14159265358979323846;
// robots/smart3.yaml: a2 = 0.70, kr1 = kr2 = 100, kr3 = 60, gravity (0, 0, -9.81)
const Smart3Constants kYaml{0.70, 100.0, 100.0, 60.0, 9.81};

struct State {
  double q[3], qd[3], sigma[3], sigmad[3];
};

State random_state(std::mt19937_64& gen, double vel) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s{};
  for (int i = 0; i < 3; ++i) {
    s.q[i] = kPi * u(gen);
    s.qd[i] = vel * u(gen);
    s.sigma[i] = vel * u(gen);
    s.sigmad[i] = 3.0 * vel * u(gen);
  }
  return s;
}

std::vector<State> states() {
  std::mt19937_64 gen(1994);
  std::vector<State> v;
  v.push_back(State{});  // all zeros
  for (double q2 : {0.0, kPi / 2, -kPi / 2})
    for (double q3 : {0.0, kPi, -kPi}) {
      State z{};
      z.q[1] = q2;
      z.q[2] = q3;
      v.push_back(z);
      for (int n = 0; n < 5; ++n) {
        State s = random_state(gen, 3.0);
        s.q[1] = q2;
        s.q[2] = q3;
        v.push_back(s);
      }
    }
  for (int n = 0; n < 50; ++n) v.push_back(random_state(gen, 100.0));  // large velocities
  for (int n = 0; n < 1000; ++n) v.push_back(random_state(gen, 3.0));
  return v;
}

// 1e-12 relative to the size of the terms an entry is made of (the products sigma*qd and the
// sigmad, times a2, plus g; kr3^2 for column 16), so cancellation is not mistaken for a bug.
double tolerance(const State& s, int col, double a, double b) {
  double vq = 0, vs = 0, vsd = 0;
  for (int i = 0; i < 3; ++i) {
    vq = std::max(vq, std::abs(s.qd[i]));
    vs = std::max(vs, std::abs(s.sigma[i]));
    vsd = std::max(vsd, std::abs(s.sigmad[i]));
  }
  double terms = 4.0 * (vq * vs + vsd) * std::max(1.0, kYaml.a2) + kYaml.g;
  if (col == 16) terms = vsd * kYaml.kr3 * (1.0 + kYaml.kr3);
  return 1e-12 * std::max({1.0, std::abs(a), std::abs(b), terms});
}

bool is_erratum(int row, int col) {
  for (int e = 0; e < dynreg::paper::smart3_errata_count; ++e)
    if (dynreg::paper::smart3_errata[e].row == row && dynreg::paper::smart3_errata[e].col == col) return true;
  return false;
}

}  // namespace

TEST_CASE("generated smart3_regressor equals the corrected paper regressor", "[paper][generated]") {
  const std::vector<State> v = states();
  REQUIRE(v.size() >= 1000);
  for (std::size_t n = 0; n < v.size(); ++n) {
    const State& s = v[n];
    double Yg[48], Yp[48];
    smart3_regressor(s.q, s.qd, s.sigma, s.sigmad, Yg);
    dynreg::paper::smart3_regressor(kYaml, s.q, s.qd, s.sigma, s.sigmad, Yp, Form::corrected);
    for (int i = 0; i < 48; ++i) {
      INFO("state " << n << ", Y" << i / 16 + 1 << "," << i % 16 + 1 << ": generated " << Yg[i] << ", paper "
                    << Yp[i]);
      REQUIRE(std::isfinite(Yg[i]));
      REQUIRE(std::abs(Yg[i] - Yp[i]) <= tolerance(s, i % 16 + 1, Yg[i], Yp[i]));
    }
  }
}

TEST_CASE("generated regressor differs from the paper as printed at exactly the errata entries",
          "[paper][generated][errata]") {
  const std::vector<State> v = states();
  std::set<std::pair<int, int>> differs;
  for (const State& s : v) {
    double Yg[48], Yp[48];
    smart3_regressor(s.q, s.qd, s.sigma, s.sigmad, Yg);
    dynreg::paper::smart3_regressor(kYaml, s.q, s.qd, s.sigma, s.sigmad, Yp, Form::as_printed);
    for (int i = 0; i < 48; ++i) {
      const int r = i / 16 + 1, c = i % 16 + 1;
      const bool same = std::abs(Yg[i] - Yp[i]) <= tolerance(s, c, Yg[i], Yp[i]);
      if (!is_erratum(r, c)) {
        INFO("Y" << r << "," << c);
        REQUIRE(same);
      } else if (!same) {
        differs.insert({r, c});
      }
    }
  }
  std::set<std::pair<int, int>> table;
  for (int e = 0; e < dynreg::paper::smart3_errata_count; ++e)
    table.insert({dynreg::paper::smart3_errata[e].row, dynreg::paper::smart3_errata[e].col});
  CHECK(differs == table);
}

TEST_CASE("generated smart3_base_parameters equals the paper's pi(theta)", "[paper][generated]") {
  std::mt19937_64 gen(33);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int n = 0; n < 1000; ++n) {
    double theta[33];
    for (double& t : theta) t = u(gen);
    if (n == 0)
      for (double& t : theta) t = 0.0;
    if (n == 1)  // alternating signs, no cancellation by chance
      for (int j = 0; j < 33; ++j) theta[j] = (j % 2) ? 1.0 : -0.5;
    double pg[16], pp[16];
    smart3_base_parameters(theta, pg);
    dynreg::paper::smart3_base_parameters(kYaml, theta, pp);
    for (int i = 0; i < 16; ++i) {
      INFO("draw " << n << ", pi" << i + 1);
      REQUIRE(std::abs(pg[i] - pp[i]) <= 1e-12 * std::max({1.0, std::abs(pg[i]), std::abs(pp[i])}));
    }
  }
  // unit vectors: every standard parameter maps identically
  for (int j = 0; j < 33; ++j) {
    double theta[33] = {};
    theta[j] = 1.0;
    double pg[16], pp[16];
    smart3_base_parameters(theta, pg);
    dynreg::paper::smart3_base_parameters(kYaml, theta, pp);
    for (int i = 0; i < 16; ++i) {
      INFO("theta index " << j << ", pi" << i + 1);
      REQUIRE(std::abs(pg[i] - pp[i]) <= 1e-12 * std::max({1.0, std::abs(pg[i]), std::abs(pp[i])}));
    }
  }
}
