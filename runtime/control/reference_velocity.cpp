#include "control/reference_velocity.hpp"
#include "eigen_decompositions.hpp"  // the decompositions, compiled once

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dynreg::control {

TaskReference task_reference(const DesiredMotion& d, const Vector3d& x, const Vector3d& xd, const Vector3d& f,
                             const Vector3d& fd, const Vector3d& force_integral, double lambda1, double lambda2) {
  TaskReference ref;
  task_reference(d, x, xd, f, fd, force_integral, lambda1, lambda2, ref);
  return ref;
}

void task_reference(const DesiredMotion& d, const Vector3d& x, const Vector3d& xd, const Vector3d& f, const Vector3d& fd,
                    const Vector3d& force_integral, double lambda1, double lambda2, TaskReference& ref) {
  const Vector3d dx = x - d.x, dxd = xd - d.v, df = f - fd;
  if (ref.r.size() < 3) ref.r.resize(3);
  if (ref.rd.size() < 3) ref.rd.resize(3);
  ref.r.head<3>() = d.v - lambda1 * dx - lambda2 * force_integral;  // (11)
  ref.rd.head<3>() = d.a - lambda1 * dxd - lambda2 * df;            // (12)
}

TaskReference with_orientation(const TaskReference& p, const OrientationError& e, const Vector3d& omega, double lambda1) {
  TaskReference ref = p;
  add_orientation(ref, e, omega, lambda1);
  return ref;
}

void add_orientation(TaskReference& ref, const OrientationError& e, const Vector3d& omega, double lambda1) {
  if (ref.r.size() < 3 || ref.rd.size() < 3)
    throw std::invalid_argument(fmt::format("add_orientation: r and rd have {} and {} entries, not the 3 position rows",
                                            ref.r.size(), ref.rd.size()));
  if (ref.r.size() != 6) ref.r.conservativeResize(6);  // not again in the next step: it keeps 6
  if (ref.rd.size() != 6) ref.rd.conservativeResize(6);
  ref.r.tail<3>() = -lambda1 * e.e;
  ref.rd.tail<3>() = -lambda1 * (e.rate * omega);
}

namespace {

// (GCC 12 warns that the fixed-size SVD's singular values "may be used uninitialized": a false
// positive inside Eigen; compute() sets every one.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
template <class Matrix>
double condition_of(const Matrix& J) {
  const Eigen::JacobiSVD<Matrix> svd(J);
  const auto& s = svd.singularValues();  // descending
  if (s.size() == 0 || !s.allFinite() || !(s.minCoeff() > 0.0)) return std::numeric_limits<double>::infinity();
  return s.maxCoeff() / s.minCoeff();
}
#pragma GCC diagnostic pop

// σ, σ̇ of eqs. (34)–(35) for a square J, through the M x M fixed-size types when M is 3 or 6 (the
// tasks of TaskKind: on the stack, unrolled; the same algorithms as the dynamic ones).
template <int M>
void square_reference(const TaskFrame& frame, const VectorXd& q, const VectorXd& qd, const MatrixXd& J, const TaskReference& ref,
                      JointReference& out) {
  using Square = Eigen::Matrix<double, M, M>;
  using Vector = Eigen::Matrix<double, M, 1>;
  // Solved into fixed-size vectors, then copied: solving straight into the VectorXd outputs takes
  // Eigen's dynamic-size triangular solver (about 300 instructions a solve more for M = 3).
  const Eigen::PartialPivLU<Square> lu{Square(J)};
  const Vector sigma = lu.solve(Vector(ref.r));  // (34)
  out.sigma = sigma;
  Vector Jdot_sigma;
  frame.jacobian_dot_times(q, qd, out.sigma, J, Jdot_sigma);
  const Vector sigmad = lu.solve(Vector(ref.rd - Jdot_sigma));  // (35)
  out.sigmad = sigmad;
}

}  // namespace

double condition_number(const MatrixXd& J) {
  if (J.rows() == 3 && J.cols() == 3) return condition_of(Eigen::Matrix3d(J));
  if (J.rows() == 6 && J.cols() == 6) return condition_of(Eigen::Matrix<double, 6, 6>(J));
  return condition_of(J);
}

JointReference joint_reference(const TaskFrame& frame, const VectorXd& q, const VectorXd& qd, const MatrixXd& J,
                               const TaskReference& ref, const PostureTask& posture, double max_condition, double t) {
  JointReference out;
  joint_reference(frame, q, qd, J, ref, posture, max_condition, t, out);
  return out;
}

void joint_reference(const TaskFrame& frame, const VectorXd& q, const VectorXd& qd, const MatrixXd& J,
                     const TaskReference& ref, const PostureTask& posture, double max_condition, double t,
                     JointReference& out) {
  if (J.rows() > J.cols()) {
    throw std::invalid_argument(
        fmt::format("J is {}x{}: a task of dimension {} needs at least as many joints", J.rows(), J.cols(), J.rows()));
  }
  if (J.rows() != frame.dim() || J.cols() != q.size() || ref.r.size() != frame.dim() || ref.rd.size() != frame.dim())
    throw std::invalid_argument(fmt::format("joint_reference: J is {}x{}, r and rd have {} and {} entries, for a task of "
                                            "dimension {} of {} joints",
                                            J.rows(), J.cols(), ref.r.size(), ref.rd.size(), frame.dim(), q.size()));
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
    return;
  }
  out.null_projector.resize(0, 0), out.null_metric.resize(0, 0);
  // J is m x m with m = frame.dim(), 3 or 6 (checked above).
  if (J.rows() == 3) square_reference<3>(frame, q, qd, J, ref, out);
  else square_reference<6>(frame, q, qd, J, ref, out);
}

JointReference joint_reference(const Manipulator& arm, const VectorXd& q, const VectorXd& qd, const MatrixXd& J,
                               const TaskReference& ref, double max_condition, double t) {
  return joint_reference(TaskFrame(arm, TaskKind::Position, q), q, qd, J, ref, PostureTask{VectorXd(), 0.0, 0.0, VectorXd()},
                         max_condition, t);
}

}  // namespace dynreg::control
