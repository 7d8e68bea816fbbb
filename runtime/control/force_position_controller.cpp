#include "control/force_position_controller.hpp"

#include <fmt/format.h>

namespace dynreg::control {

namespace {
void require_finite(const VectorXd& v, const char* what, double t) {
  if (!v.allFinite()) {
    throw ControlFault(FaultKind::NonFiniteSignal, t,
                       fmt::format("non-finite measured signal {} at t = {:.4f} s (NaN or Inf): run stopped", what, t));
  }
}
}  // namespace

ForcePositionController::ForcePositionController(const Manipulator& arm, SegmentChain trajectory,
                                                 ControllerSettings settings, VectorXd theta_hat0)
    : arm_(arm),
      trajectory_(std::move(trajectory)),
      settings_(std::move(settings)),
      setpoint_(settings_.f_commanded, settings_.contact_threshold),
      theta_hat_(std::move(theta_hat0)) {
  validate(settings_.gains, arm_.num_base());
  if (theta_hat_.size() != arm_.num_base()) {
    throw std::invalid_argument(fmt::format("controller: theta_hat has {} entries, the model {}", theta_hat_.size(), arm_.num_base()));
  }
  if (!theta_hat_.allFinite()) throw std::invalid_argument("controller: non-finite initial theta_hat");
  if (arm_.dof() != 3) throw std::invalid_argument("controller: the paper's scheme needs m = n = 3 (positioning arm)");
  if (!(settings_.Ts > 0.0)) throw std::invalid_argument("controller: sampling time must be positive");
  if (!(settings_.max_condition > 1.0)) throw std::invalid_argument("controller: max_condition must exceed 1");
}

const ControlStep& ForcePositionController::step(double t, const VectorXd& q, const VectorXd& qd, const Vector3d& f) {
  require_finite(q, "q", t);
  require_finite(qd, "qd", t);
  require_finite(f, "f", t);
  const ControlGains& G = settings_.gains;

  ControlStep s;
  s.t = t;
  s.q = q;
  s.qd = qd;
  const MatrixXd J = arm_.jacobian(q);
  s.x = arm_.position(q);
  s.xd = J * qd;
  s.f = f;
  ForceSetpoint setpoint = setpoint_;
  s.fd = setpoint.update(t, f);
  s.desired = trajectory_.at(t, setpoint.switch_time());

  // ∫Δf dt, trapezoidal over the samples (0 at the first sample).
  const Vector3d df = s.f - s.fd;
  Vector3d integral = force_integral_;
  if (steps_ > 0) integral += 0.5 * settings_.Ts * (last_df_ + df);
  s.force_integral = integral;

  s.ref = task_reference(s.desired, s.x, s.xd, s.f, s.fd, integral, G.lambda1, G.lambda2);  // (11)-(12)
  s.joint = joint_reference(arm_, q, qd, J, s.ref, settings_.max_condition, t);            // (34)-(35)

  const MatrixXd Y = arm_.regressor(q, qd, s.joint.sigma, s.joint.sigmad);
  const VectorXd slip = qd - s.joint.sigma;  // q̇ − σ
  s.theta_hat = theta_hat_;
  s.tau = Y * theta_hat_ - G.kD * J.transpose() * (J * slip) + J.transpose() * s.f;  // (33)
  if (!s.tau.allFinite()) {
    throw ControlFault(FaultKind::NonFiniteSignal, t, fmt::format("non-finite torque at t = {:.4f} s: run stopped", t));
  }

  // Commit the state only once everything is finite.
  if (G.adapt) theta_hat_ -= settings_.Ts * (G.Gamma * (Y.transpose() * slip));  // (36)
  setpoint_ = setpoint;
  force_integral_ = integral;
  last_df_ = df;
  ++steps_;
  last_ = std::move(s);
  return last_;
}

}  // namespace dynreg::control
