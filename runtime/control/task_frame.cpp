#include "control/task_frame.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace dynreg::control {

TaskFrame::TaskFrame(const Manipulator& arm, TaskKind kind, const VectorXd& q_ref) : arm_(arm), kind_(kind), q_ref_(q_ref) {
  if (dim() > arm_.dof()) {
    throw std::invalid_argument(fmt::format("task space of dimension {} needs at least {} joints; {} has {}", dim(), dim(),
                                            arm_.name(), arm_.dof()));
  }
  if (kind_ == TaskKind::PositionOrientation) axes_ = arm_.geometric_jacobian(q_ref_).bottomRows(3);
}

Eigen::Matrix3d TaskFrame::orientation(const VectorXd& q) const {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (kind_ == TaskKind::Position) return R;
  for (int i = 0; i < arm_.dof(); ++i) {
    const Vector3d w = axes_.col(i);
    if (w.squaredNorm() == 0.0) continue;  // prismatic joint: no rotation
    R = R * Eigen::AngleAxisd(q(i) - q_ref_(i), w.normalized()).toRotationMatrix();
  }
  return R;
}

MatrixXd TaskFrame::jacobian(const VectorXd& q) const {
  MatrixXd J;
  jacobian(q, J);
  return J;
}

void TaskFrame::jacobian(const VectorXd& q, MatrixXd& J) const {
  if (kind_ == TaskKind::Position) arm_.jacobian(q, J);
  else arm_.geometric_jacobian(q, J);
}

namespace {
// J̇_ω v from the axes ω_j(q) (columns of Jw) alone.
template <class AngularRows>
Vector3d angular_jacobian_dot_times(const AngularRows& Jw, const VectorXd& qd, const VectorXd& v) {
  Vector3d out = Vector3d::Zero(), w_prev = Vector3d::Zero();  // w_prev = Σ_{j<i} q̇_j ω_j
  for (int i = 0; i < Jw.cols(); ++i) {
    const Vector3d wi = Jw.col(i);
    out += v(i) * w_prev.cross(wi);
    w_prev += qd(i) * wi;
  }
  return out;
}
}  // namespace

VectorXd TaskFrame::jacobian_dot_times(const VectorXd& q, const VectorXd& qd, const VectorXd& v) const {
  VectorXd out(dim());
  jacobian_dot_times(q, qd, v, jacobian(q), out);
  return out;
}

void TaskFrame::jacobian_dot_times(const VectorXd& q, const VectorXd& qd, const VectorXd& v, const MatrixXd& J,
                                   Eigen::Ref<VectorXd> Jdv) const {
  if (Jdv.size() != dim() || J.rows() != dim() || J.cols() != arm_.dof())
    throw std::invalid_argument(fmt::format("jacobian_dot_times: J is {}x{} and Jdv has {} entries for a task of dimension {} "
                                            "of {} joints",
                                            J.rows(), J.cols(), Jdv.size(), dim(), arm_.dof()));
  Jdv.head<3>() = arm_.jacobian_dot_times(q, qd, v);
  if (kind_ == TaskKind::PositionOrientation) Jdv.tail<3>() = angular_jacobian_dot_times(J.bottomRows(3), qd, v);
}

MatrixXd TaskFrame::jacobian_dot(const VectorXd& q, const VectorXd& qd) const {
  MatrixXd Jd(dim(), arm_.dof());
  for (int j = 0; j < arm_.dof(); ++j) Jd.col(j) = jacobian_dot_times(q, qd, VectorXd::Unit(arm_.dof(), j));
  return Jd;
}

}  // namespace dynreg::control
