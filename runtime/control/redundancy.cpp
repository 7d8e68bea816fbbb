#include "control/redundancy.hpp"

namespace dynreg::control {

RedundantReference redundant_reference(const Manipulator& arm, const MatrixXd& J, const MatrixXd& Jd,
                                       const VectorXd& q, const VectorXd& qd, const VectorXd& r, const VectorXd& rd,
                                       const PostureTask& P) {
  const int n = int(J.cols()), m = int(J.rows());
  const MatrixXd W = arm.mass_matrix(q, P.pi_weight);
  const MatrixXd C = arm.coriolis_matrix(q, qd, P.pi_weight);
  const MatrixXd M = W.llt().solve(MatrixXd::Identity(n, n));
  const MatrixXd Md = -M * (C + C.transpose()) * M;  // Ẇ = C + Cᵀ
  const Eigen::LDLT<MatrixXd> A(J * M * J.transpose());
  const MatrixXd Ainv = A.solve(MatrixXd::Identity(m, m));
  const MatrixXd Jw = M * J.transpose() * Ainv;  // J#
  const MatrixXd Adot = Jd * M * J.transpose() + J * Md * J.transpose() + J * M * Jd.transpose();
  const MatrixXd Jw_dot = Md * J.transpose() * Ainv + M * Jd.transpose() * Ainv - Jw * Adot * Ainv;
  RedundantReference out;
  out.null_projector = MatrixXd::Identity(n, n) - Jw * J;
  out.null_metric = out.null_projector.transpose() * W * out.null_projector;
  const MatrixXd Ndot = -(Jw_dot * J + Jw * Jd);
  const VectorXd sigma_N = P.gain * (P.q_posture - q);
  out.sigma = Jw * r + out.null_projector * sigma_N;
  out.sigmad = Jw_dot * r + Jw * rd + Ndot * sigma_N - P.gain * (out.null_projector * qd);
  return out;
}

}  // namespace dynreg::control
