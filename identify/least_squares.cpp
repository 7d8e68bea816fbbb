#include "least_squares.hpp"
#include "eigen_decompositions.hpp"  // the decompositions, compiled once

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dynreg::ident {

Eigen::VectorXd rms_per_joint(const Eigen::MatrixXd& W, const Eigen::VectorXd& y, const Eigen::VectorXd& pi,
                              const std::vector<int>& joint_of_row, int dof) {
  const Eigen::VectorXd r = y - W * pi;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(dof), count = Eigen::VectorXd::Zero(dof);
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    sum[joint_of_row[static_cast<size_t>(i)]] += r[i] * r[i];
    count[joint_of_row[static_cast<size_t>(i)]] += 1;
  }
  // A joint without rows (all dropped) has no RMS: NaN, written as null.
  return (sum.array() / count.array()).sqrt();
}

namespace {

constexpr int kWlsIterations = 4;  // the noise levels settle in 2-3

// OLS on already weighted rows; the covariance is s^2 (W^T W)^-1.
LeastSquaresResult solve(const Eigen::MatrixXd& W, const Eigen::VectorXd& y, double min_excitation) {
  const Eigen::Index m = W.rows(), p = W.cols();
  if (m <= p) throw std::invalid_argument("least squares needs more rows than parameters");
  Eigen::VectorXd scale = W.colwise().norm().transpose();
  for (Eigen::Index i = 0; i < p; ++i)
    if (scale[i] == 0) scale[i] = 1;  // a zero column: not excited at all (caught below)
  const Eigen::MatrixXd Ws = W * scale.cwiseInverse().asDiagonal();
  Eigen::BDCSVD<Eigen::MatrixXd> svd(Ws, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  Eigen::VectorXd s_inv(p);
  const double tiny = s[0] * 1e-13;  // below: numerically zero, pseudo-inverse
  for (Eigen::Index i = 0; i < p; ++i) s_inv[i] = s[i] > tiny ? 1 / s[i] : 0;
  LeastSquaresResult res;
  res.pi_hat = scale.cwiseInverse().asDiagonal() * (svd.matrixV() * (s_inv.asDiagonal() * (svd.matrixU().transpose() * y)));
  const double s2 = (y - W * res.pi_hat).squaredNorm() / static_cast<double>(m - p);
  Eigen::MatrixXd inv_s = svd.matrixV() * s_inv.array().square().matrix().asDiagonal() * svd.matrixV().transpose();
  res.excitation.resize(p);
  for (Eigen::Index i = 0; i < p; ++i) {
    // A parameter that moves along a null direction of Ws is not determined by the data at all.
    bool null_direction = false;
    for (Eigen::Index k = 0; k < p; ++k) null_direction |= s_inv[k] == 0 && std::abs(svd.matrixV()(i, k)) > 1e-8;
    res.excitation[i] = null_direction ? 0.0 : 1 / std::sqrt(inv_s(i, i));
    if (res.excitation[i] < min_excitation) res.badly_excited.push_back(static_cast<int>(i));
  }
  res.covariance = s2 * scale.cwiseInverse().asDiagonal() * inv_s * scale.cwiseInverse().asDiagonal();
  res.std_dev = res.covariance.diagonal().cwiseSqrt();
  for (int i : res.badly_excited) res.std_dev[i] = std::numeric_limits<double>::infinity();
  res.relative_std_dev_percent = 100 * res.std_dev.array() / res.pi_hat.array().abs();
  res.joint_sigma = Eigen::VectorXd::Constant(1, std::sqrt(s2));
  return res;
}

}  // namespace

LeastSquaresResult ordinary_least_squares(const Eigen::MatrixXd& W, const Eigen::VectorXd& y,
                                          const std::vector<int>& joint_of_row, int dof, double min_excitation) {
  LeastSquaresResult r = solve(W, y, min_excitation);
  r.joint_sigma = Eigen::VectorXd::Constant(dof, r.joint_sigma[0]);
  r.rms_per_joint = rms_per_joint(W, y, r.pi_hat, joint_of_row, dof);
  const Eigen::VectorXd sv = W.bdcSvd().singularValues();
  r.condition_number = sv[sv.size() - 1] > 0 ? sv[0] / sv[sv.size() - 1] : std::numeric_limits<double>::infinity();
  return r;
}

LeastSquaresResult weighted_least_squares(const Eigen::MatrixXd& W, const Eigen::VectorXd& y,
                                          const std::vector<int>& joint_of_row, int dof, double min_excitation) {
  const LeastSquaresResult ols = ordinary_least_squares(W, y, joint_of_row, dof, min_excitation);
  const Eigen::Index m = W.rows(), p = W.cols();
  Eigen::VectorXd rows = Eigen::VectorXd::Zero(dof);
  for (int j : joint_of_row) rows[j] += 1;
  // The noise levels from the residual of the previous estimate, starting from OLS's; iterated
  // because OLS's residual on a quiet joint is inflated by the errors a noisy joint causes.
  Eigen::VectorXd rms = ols.rms_per_joint, sigma(dof);
  LeastSquaresResult r;
  for (int iteration = 0; iteration < kWlsIterations; ++iteration) {
    for (int j = 0; j < dof; ++j) {
      const double dof_j = rows[j] - static_cast<double>(p) * rows[j] / static_cast<double>(m);
      sigma[j] = rms[j] * std::sqrt(rows[j] / dof_j);
      if (!(sigma[j] > 0)) sigma[j] = std::numeric_limits<double>::min();  // an exact fit: any weight
    }
    Eigen::VectorXd w(m);
    for (Eigen::Index i = 0; i < m; ++i) w[i] = 1 / sigma[joint_of_row[static_cast<size_t>(i)]];
    r = solve(w.asDiagonal() * W, w.asDiagonal() * y, min_excitation);
    rms = rms_per_joint(W, y, r.pi_hat, joint_of_row, dof);
  }
  r.joint_sigma = sigma;
  r.rms_per_joint = rms_per_joint(W, y, r.pi_hat, joint_of_row, dof);
  r.condition_number = ols.condition_number;
  return r;
}

}  // namespace dynreg::ident
