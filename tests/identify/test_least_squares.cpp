// Least squares against Monte Carlo: the reported standard deviations must match the spread of
// the estimates over many independent noise draws; WLS must find the per-joint noise levels; a
// parameter the data cannot separate must be named.
#include "least_squares.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace dynreg::ident;

namespace {
struct Problem {
  Eigen::MatrixXd W;
  Eigen::VectorXd pi;
  std::vector<int> joint;
};
Problem problem(int rows_per_joint, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  Problem p{Eigen::MatrixXd(2 * rows_per_joint, 4), Eigen::VectorXd(4), {}};
  for (Eigen::Index i = 0; i < p.W.rows(); ++i) {
    for (Eigen::Index c = 0; c < 4; ++c) p.W(i, c) = g(rng) * (c + 1);
    p.joint.push_back(i % 2);
  }
  p.pi << 1.5, -2, 0.25, 10;
  return p;
}
}  // namespace

TEST_CASE("least squares: reported std dev matches the Monte Carlo spread (OLS and WLS)", "[identify]") {
  const Problem p = problem(100, 1);
  const Eigen::Vector2d sigma(0.1, 1.0);  // per joint
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0, 1);
  const int draws = 400;
  Eigen::MatrixXd ols(draws, 4), wls(draws, 4);
  Eigen::VectorXd wls_sd = Eigen::VectorXd::Zero(4);
  Eigen::Vector2d joint_sigma = Eigen::Vector2d::Zero();
  for (int d = 0; d < draws; ++d) {
    Eigen::VectorXd y = p.W * p.pi;
    for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += sigma[p.joint[static_cast<size_t>(i)]] * g(rng);
    const auto o = ordinary_least_squares(p.W, y, p.joint, 2, 1e-3);
    const auto w = weighted_least_squares(p.W, y, p.joint, 2, 1e-3);
    ols.row(d) = o.pi_hat.transpose(), wls.row(d) = w.pi_hat.transpose();
    wls_sd += w.std_dev / draws, joint_sigma += w.joint_sigma / draws;
  }
  for (int c = 0; c < 4; ++c) {
    const double o_spread = std::sqrt((ols.col(c).array() - ols.col(c).mean()).square().sum() / (draws - 1));
    const double w_spread = std::sqrt((wls.col(c).array() - wls.col(c).mean()).square().sum() / (draws - 1));
    CHECK(wls.col(c).mean() == Approx(p.pi[c]).margin(4 * w_spread / std::sqrt(draws)));  // unbiased
    CHECK(wls_sd[c] == Approx(w_spread).epsilon(0.12));
    // OLS assumes one common noise level: its reported sd is not its true spread here, but WLS
    // (the right weights) must beat OLS's actual spread.
    CHECK(w_spread < o_spread);
  }
  CHECK(joint_sigma[0] == Approx(sigma[0]).epsilon(0.05));
  CHECK(joint_sigma[1] == Approx(sigma[1]).epsilon(0.05));
}

TEST_CASE("least squares: OLS std dev matches Monte Carlo with one noise level; %sigma is 100 sd/|pi|", "[identify]") {
  const Problem p = problem(80, 5);
  std::mt19937 rng(6);
  std::normal_distribution<double> g(0, 0.3);
  const int draws = 400;
  Eigen::MatrixXd est(draws, 4);
  Eigen::VectorXd sd = Eigen::VectorXd::Zero(4);
  for (int d = 0; d < draws; ++d) {
    Eigen::VectorXd y = p.W * p.pi;
    for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += g(rng);
    const auto o = ordinary_least_squares(p.W, y, p.joint, 2, 1e-3);
    est.row(d) = o.pi_hat.transpose();
    sd += o.std_dev / draws;
    CHECK(o.relative_std_dev_percent[3] == Approx(100 * o.std_dev[3] / std::abs(o.pi_hat[3])));
  }
  for (int c = 0; c < 4; ++c)
    CHECK(sd[c] == Approx(std::sqrt((est.col(c).array() - est.col(c).mean()).square().sum() / (draws - 1))).epsilon(0.12));
}

TEST_CASE("least squares: a column the data cannot separate from the others is reported", "[identify]") {
  Problem p = problem(50, 9);
  std::mt19937 rng(10);
  std::normal_distribution<double> g(0, 1);
  Eigen::VectorXd y = p.W * p.pi;
  CHECK(ordinary_least_squares(p.W, y, p.joint, 2, 1e-3).badly_excited.empty());
  for (Eigen::Index i = 0; i < p.W.rows(); ++i) p.W(i, 2) = 2 * p.W(i, 1) + 1e-6 * g(rng);  // nearly collinear
  const auto r = ordinary_least_squares(p.W, y, p.joint, 2, 1e-3);
  CHECK(r.badly_excited == std::vector<int>{1, 2});
  for (Eigen::Index i = 0; i < p.W.rows(); ++i) p.W(i, 3) = 0;  // not excited at all
  const auto z = ordinary_least_squares(p.W, y, p.joint, 2, 1e-3);
  CHECK(std::find(z.badly_excited.begin(), z.badly_excited.end(), 3) != z.badly_excited.end());
  CHECK(std::isinf(z.std_dev[3]));
}

TEST_CASE("least squares: per-joint RMS of the residual", "[identify]") {
  Eigen::MatrixXd W(4, 1);
  W << 1, 1, 1, 1;
  Eigen::VectorXd y(4), pi(1);
  y << 1, 3, 2, 2;  // joints 0, 1, 0, 1
  pi << 2;
  const Eigen::VectorXd r = rms_per_joint(W, y, pi, {0, 1, 0, 1}, 2);
  CHECK(r[0] == Approx(std::sqrt(0.5)));
  CHECK(r[1] == Approx(std::sqrt(0.5)));
}
