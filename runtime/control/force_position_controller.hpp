#pragma once
// The adaptive parallel force/position controller in its joint-space form (section 5):
//   τ = Y(q, q̇, σ, σ̇)·θ̂ − k_D·Jᵀ(q)J(q)(q̇ − σ) + Jᵀ(q)·f            eq. (33)
//   σ = J⁻¹ r,  σ̇ = J⁻¹(ṙ − J̇σ)                                       eqs. (34)–(35)
//   r, ṙ from eqs. (11)–(12) with the integral of the force error
//   θ̂̇ = −Γ·Yᵀ(q, q̇, σ, σ̇)(q̇ − σ)                                      eq. (36)
// θ̂ is the base parameter vector π (p entries). Discrete implementation at sampling time T_s:
// τ is computed from the samples at t_k and held over [t_k, t_k + T_s); ∫Δf dt by the
// trapezoidal rule over the samples; eq. (36) by explicit Euler, θ̂_{k+1} = θ̂_k + T_s·θ̂̇_k
// (τ_k uses θ̂_k). Known-parameter mode (gains.adapt = false) keeps θ̂ constant.
#include "control/force_setpoint.hpp"
#include "control/gains.hpp"
#include "control/reference_velocity.hpp"
#include "control/segment_chain.hpp"

namespace dynreg::control {

struct ControllerSettings {
  ControlGains gains;
  double Ts = 0.002;                                  // sampling time T_s [s]
  Vector3d f_commanded{30.0, 0.0, 0.0};               // f_d after the first sensed contact [N]
  double contact_threshold = 0.0;                     // ‖f‖ above this is a "non-null" force [N]
  double max_condition = 1e3;                         // cond(J) above this stops the run
};

// Everything the controller computed at one sample (for logs, V of eq. (31) and tests).
struct ControlStep {
  double t = 0;
  VectorXd q, qd;
  Vector3d x, xd;          // x, ẋ = J q̇
  DesiredMotion desired;   // x_d, ẋ_d, ẍ_d
  Vector3d f, fd;          // measured force, set point
  Vector3d force_integral;  // ∫₀ᵗ Δf dt used in r
  TaskReference ref;        // r, ṙ
  JointReference joint;     // σ, σ̇, cond(J)
  VectorXd tau;             // τ of eq. (33), held over the period
  VectorXd theta_hat;       // θ̂ used in τ (before this period's update)
};

class ForcePositionController {
 public:
  // Validates the gains (GainError) and sizes. theta_hat0: initial π̂ (p entries).
  ForcePositionController(const Manipulator& arm, SegmentChain trajectory, ControllerSettings settings,
                          VectorXd theta_hat0);

  // One control period from the samples (q, q̇, f) at t. Throws ControlFault on a non-finite
  // measurement (NonFiniteSignal) or a near-singular J (SingularJacobian); the state is then
  // left as it was before the call.
  const ControlStep& step(double t, const VectorXd& q, const VectorXd& qd, const Vector3d& f);

  const VectorXd& theta_hat() const { return theta_hat_; }
  const ControlStep& last() const { return last_; }
  const ForceSetpoint& setpoint() const { return setpoint_; }
  const SegmentChain& trajectory() const { return trajectory_; }
  const ControllerSettings& settings() const { return settings_; }
  const Manipulator& arm() const { return arm_; }
  int steps() const { return steps_; }

 private:
  const Manipulator& arm_;
  SegmentChain trajectory_;
  ControllerSettings settings_;
  ForceSetpoint setpoint_;
  VectorXd theta_hat_;
  Vector3d force_integral_ = Vector3d::Zero();
  Vector3d last_df_ = Vector3d::Zero();
  int steps_ = 0;
  ControlStep last_;
};

}  // namespace dynreg::control
