#include "control/reference_velocity.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dynreg::control {

TaskReference task_reference(const DesiredMotion& d, const Vector3d& x, const Vector3d& xd, const Vector3d& f,
                             const Vector3d& fd, const Vector3d& force_integral, double lambda1, double lambda2) {
  TaskReference ref;
  const Vector3d dx = x - d.x, dxd = xd - d.v, df = f - fd;
  ref.r = d.v - lambda1 * dx - lambda2 * force_integral;  // (11)
  ref.rd = d.a - lambda1 * dxd - lambda2 * df;            // (12)
  return ref;
}

TaskReference with_orientation(const TaskReference& p, const OrientationError& e, const Vector3d& omega, double lambda1) {
  TaskReference ref;
  ref.r.resize(6);
  ref.rd.resize(6);
  ref.r << p.r, -lambda1 * e.e;
  ref.rd << p.rd, -lambda1 * (e.rate * omega);
  return ref;
}

double condition_number(const MatrixXd& J) {
  const Eigen::JacobiSVD<MatrixXd> svd(J);
  const auto& s = svd.singularValues();
  if (s.size() == 0 || !(s(s.size() - 1) > 0.0)) return std::numeric_limits<double>::infinity();
  return s(0) / s(s.size() - 1);
}

JointReference joint_reference(const TaskFrame& frame, const VectorXd& q, const VectorXd& qd, const MatrixXd& J,
                               const TaskReference& ref, const PostureTask& posture, double max_condition, double t) {
  if (J.rows() > J.cols()) {
    throw std::invalid_argument(
        fmt::format("J is {}x{}: a task of dimension {} needs at least as many joints", J.rows(), J.cols(), J.rows()));
  }
  JointReference out;
  out.condition = condition_number(J);
  if (!(out.condition <= max_condition)) {
    throw ControlFault(FaultKind::SingularJacobian, t,
                       fmt::format("near-singular Jacobian at t = {:.4f} s: cond(J) = {:.4g} exceeds {:.4g} "
                                   "(q = [{:.5f}]); J^-1 of eqs. (34)-(35) not computed",
                                   t, out.condition, max_condition, fmt::join(q.data(), q.data() + q.size(), ", ")));
  }
  if (J.rows() < J.cols()) {
    RedundantReference red = redundant_reference(frame.arm(), J, frame.jacobian_dot(q, qd), q, qd, ref.r, ref.rd, posture);
    out.sigma = std::move(red.sigma);
    out.sigmad = std::move(red.sigmad);
    out.null_projector = std::move(red.null_projector);
    out.null_metric = std::move(red.null_metric);
    return out;
  }
  const Eigen::PartialPivLU<MatrixXd> lu(J);
  out.sigma = lu.solve(ref.r);                                                 // (34)
  out.sigmad = lu.solve(ref.rd - frame.jacobian_dot_times(q, qd, out.sigma));  // (35)
  return out;
}

JointReference joint_reference(const Manipulator& arm, const VectorXd& q, const VectorXd& qd, const MatrixXd& J,
                               const TaskReference& ref, double max_condition, double t) {
  return joint_reference(TaskFrame(arm, TaskKind::Position, q), q, qd, J, ref, PostureTask{VectorXd(), 0.0, 0.0, VectorXd()},
                         max_condition, t);
}

}  // namespace dynreg::control
