#include "control/force_position_controller.hpp"

#include <fmt/format.h>

#include <cmath>

namespace dynreg::control {

namespace {
// (A template, not const VectorXd&: the fixed-size f would be copied into a heap temporary.)
template <class Vector>
void require_finite(const Vector& v, const char* what, double t) {
  if (!v.allFinite()) {
    throw ControlFault(FaultKind::NonFiniteSignal, t,
                       fmt::format("non-finite measured signal {} at t = {:.4f} s (NaN or Inf): run stopped", what, t));
  }
}

void validate_settings(const ControllerSettings& s, const TaskFrame& frame) {
  const Manipulator& arm = frame.arm();
  if (!(s.Ts > 0.0) || !std::isfinite(s.Ts)) throw std::invalid_argument("controller: sampling time must be positive");
  if (!(s.max_condition > 1.0)) throw std::invalid_argument("controller: max_condition must exceed 1");
  if (!(s.contact_threshold >= 0.0)) throw std::invalid_argument("controller: contact threshold must be >= 0");
  if (!s.f_commanded.allFinite()) throw std::invalid_argument("controller: commanded force must be finite");
  if (frame.kind() == TaskKind::PositionOrientation && !(s.gains.kD_orientation > 0.0 && std::isfinite(s.gains.kD_orientation))) {
    throw GainError(fmt::format("gain kD_orientation = {} must be positive and finite for the 6-dimensional task",
                                s.gains.kD_orientation));
  }
  if (arm.dof() > frame.dim()) {
    const PostureTask& P = s.posture;
    if (P.q_posture.size() != arm.dof() || !P.q_posture.allFinite()) {
      throw std::invalid_argument(fmt::format("controller: {} joints for a task of dimension {}: the posture q_P needs {} "
                                              "finite entries (has {})",
                                              arm.dof(), frame.dim(), arm.dof(), P.q_posture.size()));
    }
    if (!(P.gain >= 0.0) || !(P.damping >= 0.0)) {
      throw GainError(fmt::format("posture gain k_P = {} and null-space damping k_N = {} must be >= 0", P.gain, P.damping));
    }
  }
}
}  // namespace

Eigen::VectorXd damping_diagonal(const ControlGains& g, int m) {
  VectorXd k(m);
  k.head<3>().setConstant(g.kD);
  if (m == 6) k.tail<3>().setConstant(g.kD_orientation);
  return k;
}

ForcePositionController::ForcePositionController(TaskFrame frame, SegmentChain trajectory, ControllerSettings settings,
                                                 VectorXd pi_hat0)
    : frame_(std::move(frame)),
      trajectory_(std::move(trajectory)),
      settings_(std::move(settings)),
      setpoint_(settings_.f_commanded, settings_.contact_threshold),
      pi_hat_(std::move(pi_hat0)) {
  const Manipulator& arm = frame_.arm();
  validate(settings_.gains, arm.num_base());
  if (pi_hat_.size() != arm.num_base()) {
    throw std::invalid_argument(fmt::format("controller: pi_hat has {} entries, the model {}", pi_hat_.size(), arm.num_base()));
  }
  if (!pi_hat_.allFinite()) throw std::invalid_argument("controller: non-finite initial pi_hat");
  validate_settings(settings_, frame_);
  if (settings_.posture.pi_weight.size() == 0) settings_.posture.pi_weight = pi_hat_;
  KD_ = damping_diagonal(settings_.gains, frame_.dim());
  const MatrixXd& Gamma = settings_.gains.Gamma;
  if (Gamma.size() && Gamma.isDiagonal(0.0)) gamma_diagonal_ = Gamma.diagonal();
  size_work_arrays();
}

// Every array a step writes gets its size now, in both records (they alternate as the record being
// built), so that no step allocates, the first included, in whatever thread it runs.
void ForcePositionController::size_work_arrays() {
  const int n = frame_.arm().dof(), m = frame_.dim(), p = frame_.arm().num_base();
  for (ControlStep& s : records_) {
    s.q.setZero(n), s.qd.setZero(n), s.tau.setZero(n), s.pi_hat = pi_hat_;
    s.ref.r.setZero(m), s.ref.rd.setZero(m);
    s.joint.sigma.setZero(n), s.joint.sigmad.setZero(n);
  }
  J_.setZero(m, n);
  task_velocity_.setZero(m), damped_.setZero(m);
  slip_.setZero(n);
  Yt_slip_.setZero(p), adaptation_.setZero(p);
}

ForcePositionController::ForcePositionController(const Manipulator& arm, SegmentChain trajectory,
                                                 ControllerSettings settings, VectorXd pi_hat0)
    : ForcePositionController(TaskFrame(arm, TaskKind::Position, VectorXd::Zero(arm.dof())), std::move(trajectory),
                              std::move(settings), std::move(pi_hat0)) {}

const ControlStep& ForcePositionController::step(double t, const VectorXd& q, const VectorXd& qd, const Vector3d& f) {
  require_finite(q, "q", t);
  require_finite(qd, "qd", t);
  require_finite(f, "f", t);
  const ControlGains& G = settings_.gains;
  const Manipulator& arm = frame_.arm();

  ControlStep& s = records_[1 - last_];  // its arrays keep their storage from the step before last
  s.t = t;
  s.q = q;
  s.qd = qd;
  frame_.jacobian(q, J_);
  const MatrixXd& J = J_;
  // J is at most 6 x 32: coefficient-wise products (lazyProduct) beat Eigen's blocked GEMV kernels.
  task_velocity_.noalias() = J.lazyProduct(qd);
  s.x = frame_.position(q);
  s.xd = task_velocity_.head<3>();
  s.f = f;
  ForceSetpoint setpoint = setpoint_;
  s.fd = setpoint.update(t, f);
  s.desired = trajectory_.at(t, setpoint.switch_time());

  // ∫Δf dt, trapezoidal over the samples (0 at the first sample).
  const Vector3d df = s.f - s.fd;
  Vector3d integral = force_integral_;
  if (steps_ > 0) integral += 0.5 * settings_.Ts * (last_df_ + df);
  s.force_integral = integral;

  task_reference(s.desired, s.x, s.xd, s.f, s.fd, integral, G.lambda1, G.lambda2, s.ref);  // (11)-(12)
  if (frame_.kind() == TaskKind::PositionOrientation) {
    s.omega = task_velocity_.tail<3>();
    s.orientation = orientation_error(frame_.orientation(q), Eigen::Matrix3d::Identity());
    add_orientation(s.ref, s.orientation, s.omega, G.lambda1);
  }
  joint_reference(frame_, q, qd, J, s.ref, settings_.posture, settings_.max_condition, t, s.joint);  // (34)-(35)

  slip_ = qd - s.joint.sigma;  // q̇ − σ
  s.pi_hat = pi_hat_;
  // (33): τ = Y π̂ − Jᵀ K_D J (q̇ − σ) + J_vᵀ f, each product into its kept array.
  arm.regressor_times(q, qd, s.joint.sigma, s.joint.sigmad, pi_hat_, s.tau);
  damped_.noalias() = J.lazyProduct(slip_);
  damped_.array() *= KD_.array();
  s.tau.noalias() -= J.transpose().lazyProduct(damped_);
  s.tau.noalias() += J.topRows<3>().transpose().lazyProduct(s.f);
  if (s.joint.null_metric.size()) s.tau -= settings_.posture.damping * (s.joint.null_metric * slip_);
  if (!s.tau.allFinite()) {
    throw ControlFault(FaultKind::NonFiniteSignal, t, fmt::format("non-finite torque at t = {:.4f} s: run stopped", t));
  }

  // Commit the state only once everything is finite.
  if (G.adapt()) {
    arm.regressor_transpose_times(q, qd, s.joint.sigma, s.joint.sigmad, slip_, Yt_slip_);
    if (gamma_diagonal_.size()) adaptation_ = gamma_diagonal_.cwiseProduct(Yt_slip_);
    else adaptation_.noalias() = G.Gamma * Yt_slip_;
    pi_hat_ -= settings_.Ts * adaptation_;  // (36)
  }
  setpoint_ = setpoint;
  force_integral_ = integral;
  last_df_ = df;
  ++steps_;
  last_ = 1 - last_;  // the record just built is the last; the other one is built next
  return records_[last_];
}

}  // namespace dynreg::control
