#include "control/reference_velocity.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>

namespace dynreg::control {

TaskReference task_reference(const DesiredMotion& d, const Vector3d& x, const Vector3d& xd, const Vector3d& f,
                             const Vector3d& fd, const Vector3d& force_integral, double lambda1, double lambda2) {
  TaskReference ref;
  const Vector3d dx = x - d.x, dxd = xd - d.v, df = f - fd;
  ref.r = d.v - lambda1 * dx - lambda2 * force_integral;  // (11)
  ref.rd = d.a - lambda1 * dxd - lambda2 * df;            // (12)
  return ref;
}

double condition_number(const MatrixXd& J) {
  const Eigen::JacobiSVD<MatrixXd> svd(J);
  const auto& s = svd.singularValues();
  if (s.size() == 0 || !(s(s.size() - 1) > 0.0)) return std::numeric_limits<double>::infinity();
  return s(0) / s(s.size() - 1);
}

JointReference joint_reference(const Manipulator& arm, const VectorXd& q, const VectorXd& qd, const MatrixXd& J,
                               const TaskReference& ref, double max_condition, double t) {
  if (J.rows() != J.cols()) {
    throw ControlFault(FaultKind::SingularJacobian, t,
                       fmt::format("J is {}x{}: eqs. (34)-(35) need a square (non-redundant) Jacobian", J.rows(), J.cols()));
  }
  JointReference out;
  out.condition = condition_number(J);
  if (!(out.condition <= max_condition)) {
    throw ControlFault(FaultKind::SingularJacobian, t,
                       fmt::format("near-singular Jacobian at t = {:.4f} s: cond(J) = {:.4g} exceeds {:.4g} "
                                   "(q = [{:.5f}]); J^-1 of eqs. (34)-(35) not computed",
                                   t, out.condition, max_condition, fmt::join(q.data(), q.data() + q.size(), ", ")));
  }
  const Eigen::PartialPivLU<MatrixXd> lu(J);
  out.sigma = lu.solve(ref.r);                                              // (34)
  out.sigmad = lu.solve(ref.rd - arm.jacobian_dot_times(q, qd, out.sigma));  // (35)
  return out;
}

}  // namespace dynreg::control
