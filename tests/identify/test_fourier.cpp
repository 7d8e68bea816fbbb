// The Fourier excitation (fourier.hpp): at rest at the start and after every whole period, and q,
// qd, qdd consistent with each other, checked by finite differences of q (an independent path).
#include "fourier.hpp"

#include <catch2/catch.hpp>

#include <random>

using dynreg::ident::FourierTrajectory;

namespace {
FourierTrajectory random_trajectory(int n, int K, double f, unsigned seed) {
  FourierTrajectory t(n, K, f);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd x(t.num_free_parameters());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = u(rng);
  t.set_free_parameters(x);
  return t;
}
}  // namespace

TEST_CASE("fourier: starts and ends at rest, at the same position, after whole periods", "[identify]") {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const FourierTrajectory t = random_trajectory(3, 2 + static_cast<int>(seed), 0.1 * seed, seed);
    for (double T : {0.0, t.period(), 3 * t.period()}) {
      const auto s = t.at(T);
      CHECK(s.qd.cwiseAbs().maxCoeff() < 1e-12);
      CHECK(s.qdd.cwiseAbs().maxCoeff() < 1e-11);
      CHECK((s.q - t.at(0).q).cwiseAbs().maxCoeff() < 1e-12);
    }
    CHECK(t.at(0.37 * t.period()).qd.cwiseAbs().maxCoeff() > 1e-3);  // and moves in between
  }
}

TEST_CASE("fourier: qd and qdd are the derivatives of q (central differences)", "[identify]") {
  const FourierTrajectory t = random_trajectory(4, 5, 0.2, 11);
  const double h = 1e-5;
  for (double time : {0.3, 1.1, 2.9, 4.2}) {
    const auto s = t.at(time), a = t.at(time - h), b = t.at(time + h);
    CHECK(((b.q - a.q) / (2 * h) - s.qd).cwiseAbs().maxCoeff() < 1e-7);
    CHECK(((b.qd - a.qd) / (2 * h) - s.qdd).cwiseAbs().maxCoeff() < 1e-6);
  }
}

TEST_CASE("fourier: free parameters round-trip and one harmonic is refused", "[identify]") {
  const FourierTrajectory t = random_trajectory(2, 4, 0.5, 3);
  FourierTrajectory u(2, 4, 0.5);
  u.set_free_parameters(t.free_parameters());
  CHECK((u.a() - t.a()).norm() == 0);
  CHECK((u.b() - t.b()).norm() == 0);
  CHECK_THROWS(FourierTrajectory(2, 1, 0.5));
}
