#include "control/lyapunov.hpp"

namespace dynreg::control {

LyapunovTerms lyapunov(const TaskFrame& frame, const ControlStep& st, const ControlGains& G, const CompliantPlane& plane,
                       const VectorXd& pi_true) {
  LyapunovTerms L;
  const Manipulator& arm = frame.arm();
  const Vector3d& n = plane.n;
  const double k = plane.k, l1 = G.lambda1, l2 = G.lambda2, kD = G.kD;
  const Eigen::Matrix3d nnT = n * n.transpose();
  const VectorXd slip = st.qd - st.joint.sigma;

  L.e = frame.jacobian(st.q) * slip;                                                      // e = ẋ − r
  const Vector3d d = nnT * (st.fd / k + plane.x0 - st.desired.x);                         // (21)
  const Vector3d x_eq = (Eigen::Matrix3d::Identity() - nnT) * st.desired.x + nnT * (st.fd / k + plane.x0);  // (15)
  L.s = st.x - x_eq;                                                                      // (19)
  L.h = n.dot(st.force_integral + (l1 / l2) * d);                                         // (24)

  L.kinetic = 0.5 * slip.dot(arm.mass_matrix(st.q, pi_true) * slip);
  L.position = l1 * kD * L.s.squaredNorm() + 2.0 * l2 * kD * L.h * n.dot(L.s) + l1 * l2 * kD / k * L.h * L.h;
  if (frame.kind() == TaskKind::PositionOrientation) L.orientation = 2.0 * l1 * G.kD_orientation * st.orientation.potential();
  if (G.adapt()) {
    const VectorXd err = st.pi_hat - pi_true;
    L.parameter = 0.5 * err.dot(G.Gamma.ldlt().solve(err));
  }
  L.V = L.kinetic + L.position + L.orientation + L.parameter;
  return L;
}

LyapunovTerms lyapunov(const Manipulator& arm, const ControlStep& st, const ControlGains& G, const CompliantPlane& plane,
                       const VectorXd& pi_true) {
  return lyapunov(TaskFrame(arm, TaskKind::Position, st.q), st, G, plane, pi_true);
}

}  // namespace dynreg::control
