#include "control/lyapunov.hpp"

namespace dynreg::control {

LyapunovTerms lyapunov(const Manipulator& arm, const ControlStep& st, const ControlGains& G,
                       const CompliantPlane& plane, const VectorXd& pi_true) {
  LyapunovTerms L;
  const Vector3d& n = plane.n;
  const double k = plane.k, l1 = G.lambda1, l2 = G.lambda2, kD = G.kD;
  const Eigen::Matrix3d nnT = n * n.transpose();
  const MatrixXd J = arm.jacobian(st.q);
  const MatrixXd Jinv = J.inverse();
  const MatrixXd Bx = Jinv.transpose() * arm.mass_matrix(st.q, pi_true) * Jinv;

  L.e = J * (st.qd - st.joint.sigma);                                                     // e = ẋ − r
  const Vector3d d = nnT * (st.fd / k + plane.x0 - st.desired.x);                         // (21)
  const Vector3d x_eq = (Eigen::Matrix3d::Identity() - nnT) * st.desired.x + nnT * (st.fd / k + plane.x0);  // (15)
  L.s = st.x - x_eq;                                                                      // (19)
  L.h = n.dot(st.force_integral + (l1 / l2) * d);                                         // (24)

  L.kinetic = 0.5 * L.e.dot(Bx * L.e);
  L.position = l1 * kD * L.s.squaredNorm() + 2.0 * l2 * kD * L.h * n.dot(L.s) + l1 * l2 * kD / k * L.h * L.h;
  if (G.adapt) {
    const VectorXd err = st.theta_hat - pi_true;
    L.parameter = 0.5 * err.dot(G.Gamma.ldlt().solve(err));
  }
  L.V = L.kinetic + L.position + L.parameter;
  return L;
}

}  // namespace dynreg::control
