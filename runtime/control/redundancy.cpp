#include "control/redundancy.hpp"

namespace dynreg::control {

RedundantReference redundant_reference(const MatrixXd& J, const MatrixXd& Jd, const VectorXd& q, const VectorXd& qd,
                                       const VectorXd& r, const VectorXd& rd, const PostureTask& P) {
  const int n = int(J.cols());
  const Eigen::LDLT<MatrixXd> A(J * J.transpose());
  const MatrixXd Jp = A.solve(J).transpose();  // J⁺ = Jᵀ A⁻¹ (A symmetric)
  const MatrixXd Adot = Jd * J.transpose() + J * Jd.transpose();
  const MatrixXd Jp_dot = A.solve(Jd).transpose() - Jp * Adot * A.solve(MatrixXd::Identity(J.rows(), J.rows()));
  RedundantReference out;
  out.null_projector = MatrixXd::Identity(n, n) - Jp * J;
  const MatrixXd Ndot = -(Jp_dot * J + Jp * Jd);
  const VectorXd sigma_N = P.gain * (P.q_posture - q);
  out.sigma = Jp * r + out.null_projector * sigma_N;
  out.sigmad = Jp_dot * r + Jp * rd + Ndot * sigma_N - P.gain * (out.null_projector * qd);
  return out;
}

}  // namespace dynreg::control
