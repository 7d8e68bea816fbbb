#pragma once
// Least squares on the base parameters: y = W pi + e, rows grouped by joint.
//
//   OLS:  pi^ = argmin |W pi - y|^2,  s^2 = |y - W pi^|^2 / (m - p),  Cov = s^2 (W^T W)^-1
//   WLS:  per-joint noise variances from the residual, s_j^2 = |r_j|^2 / (m_j - p m_j / m), first
//         of OLS, then of the previous WLS estimate (4 rounds); rows of joint j divided by s_j,
//         then OLS on the weighted system:
//         Cov = s_w^2 (W^T S^-1 W)^-1 with s_w^2 = |S^-1/2 r|^2 / (m - p) (about 1)
//   std_dev_i = sqrt(Cov_ii), relative %sigma_i = 100 std_dev_i / |pi^_i|
//
// Solved through the SVD of W with unit-norm columns (scale-free). Excitation of parameter i:
// the distance of W's unit-norm column i to the span of the other columns, 1/sqrt((Ws^T Ws)^-1_ii)
// in (0, 1]; below `min_excitation` the parameter is reported as badly excited.
#include <Eigen/Dense>

#include <vector>

namespace dynreg::ident {

struct LeastSquaresResult {
  Eigen::VectorXd pi_hat, std_dev, relative_std_dev_percent;
  Eigen::MatrixXd covariance;
  Eigen::VectorXd excitation;      // per parameter, (0, 1]
  Eigen::VectorXd joint_sigma;     // per joint noise std used (WLS) or the common s (OLS)
  Eigen::VectorXd rms_per_joint;   // of the unweighted residual y - W pi^
  double condition_number = 0;     // of W as given (unscaled, unweighted)
  std::vector<int> badly_excited;  // parameter indices
};

// joint_of_row[r] in 0..dof-1.
LeastSquaresResult ordinary_least_squares(const Eigen::MatrixXd& W, const Eigen::VectorXd& y,
                                          const std::vector<int>& joint_of_row, int dof, double min_excitation);
LeastSquaresResult weighted_least_squares(const Eigen::MatrixXd& W, const Eigen::VectorXd& y,
                                          const std::vector<int>& joint_of_row, int dof, double min_excitation);
// Per-joint RMS of y - W pi.
Eigen::VectorXd rms_per_joint(const Eigen::MatrixXd& W, const Eigen::VectorXd& y, const Eigen::VectorXd& pi,
                              const std::vector<int>& joint_of_row, int dof);

}  // namespace dynreg::ident
