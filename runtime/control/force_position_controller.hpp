#pragma once
// The adaptive parallel force/position controller in its joint-space form (section 5):
//   τ = Y(q, q̇, σ, σ̇)·π̂ − Jᵀ(q)K_D J(q)(q̇ − σ) − k_N·NᵀWN(q̇ − σ) + J_vᵀ(q)·f   eq. (33)
//   σ, σ̇ of eqs. (34)–(35) (J⁻¹ for n = m, redundancy.hpp for n > m)
//   r, ṙ from eqs. (11)–(12) with the integral of the force error (+ orientation rows, m = 6)
//   π̂̇ = −Γ·Yᵀ(q, q̇, σ, σ̇)(q̇ − σ)                                                  eq. (36)
// π̂ estimates the base parameters π (p entries). K_D = k_D·I₃ for the paper's m = 3,
// diag(k_D·I₃, k_D,o·I₃) for m = 6; the k_N term exists only when n > m (redundancy.hpp). The
// contact force acts at x, so only the position rows J_v see f. Y·π̂ and Yᵀ(q̇ − σ) come from
// the model's fused products (RobotModel::regressor_times, regressor_transpose_times).
// Discrete implementation at sampling time T_s: τ is computed from the samples at t_k and held
// over [t_k, t_k + T_s); ∫Δf dt by the trapezoidal rule over the samples; eq. (36) by explicit
// Euler, π̂_{k+1} = π̂_k + T_s·π̂̇_k (τ_k uses π̂_k). Adaptation::Off keeps π̂ constant.
// Real time: for n = m (and up to 32 joints) no step allocates memory, the first included, in any
// thread: the work arrays are sized by the constructor and the record of a step is built in the
// other of two ControlSteps, which then becomes last() (tested). For n > m the generalized
// inverse allocates.
#include "control/force_setpoint.hpp"
#include "control/gains.hpp"
#include "control/reference_velocity.hpp"
#include "control/segment_chain.hpp"

namespace dynreg::control {

// No defaults here (runtime/casestudy/case_config.hpp holds them); unset values fail the
// controller's checks.
struct ControllerSettings {
  ControlGains gains;
  double Ts = kUnset;                          // sampling time T_s [s]
  Vector3d f_commanded = Vector3d::Constant(kUnset);  // f_d after the first sensed contact [N]
  double contact_threshold = kUnset;           // ‖f‖ above this is a "non-null" force [N]
  double max_condition = kUnset;               // cond(J) above this stops the run
  PostureTask posture{VectorXd(), kUnset, kUnset, VectorXd()};  // n > m only: q_P, k_P, k_N, π_W
};

// Everything the controller computed at one sample (for logs, V of eq. (31) and tests).
struct ControlStep {
  double t = 0;
  VectorXd q, qd;
  Vector3d x, xd;          // x, ẋ = J_v q̇
  Vector3d omega = Vector3d::Zero();  // ω = J_ω q̇ (m = 6)
  OrientationError orientation;       // e_o of R̃ against the desired orientation (m = 6)
  DesiredMotion desired;   // x_d, ẋ_d, ẍ_d
  Vector3d f, fd;          // measured force, set point
  Vector3d force_integral;  // ∫₀ᵗ Δf dt used in r
  TaskReference ref;        // r, ṙ (m)
  JointReference joint;     // σ, σ̇, cond(J)
  VectorXd tau;             // τ of eq. (33), held over the period
  VectorXd pi_hat;          // π̂ used in τ (before this period's update)
};

class ForcePositionController {
 public:
  // Validates the gains (GainError) and sizes. pi_hat0: initial π̂ (p entries). The desired
  // orientation (m = 6) is the one of frame.orientation at its reference configuration: R̃ = I.
  ForcePositionController(TaskFrame frame, SegmentChain trajectory, ControllerSettings settings, VectorXd pi_hat0);
  // The paper's case: position task (m = 3) of a 3-joint arm.
  ForcePositionController(const Manipulator& arm, SegmentChain trajectory, ControllerSettings settings,
                          VectorXd pi_hat0);

  // One control period from the samples (q, q̇, f) at t. Throws ControlFault on a non-finite
  // measurement (NonFiniteSignal) or a near-singular J (SingularJacobian); the state is then
  // left as it was before the call.
  const ControlStep& step(double t, const VectorXd& q, const VectorXd& qd, const Vector3d& f);

  const VectorXd& pi_hat() const { return pi_hat_; }
  const ControlStep& last() const { return records_[last_]; }
  const ForceSetpoint& setpoint() const { return setpoint_; }
  const SegmentChain& trajectory() const { return trajectory_; }
  const ControllerSettings& settings() const { return settings_; }
  const Manipulator& arm() const { return frame_.arm(); }
  const TaskFrame& frame() const { return frame_; }
  int steps() const { return steps_; }

 private:
  TaskFrame frame_;
  SegmentChain trajectory_;
  ControllerSettings settings_;
  ForceSetpoint setpoint_;
  VectorXd pi_hat_;
  Vector3d force_integral_ = Vector3d::Zero();
  Vector3d last_df_ = Vector3d::Zero();
  int steps_ = 0;
  // The last step's record and the one being built: a step fills records_[1 - last_] and, once
  // everything in it is finite, makes it the last (an index flip: no record is copied or moved).
  ControlStep records_[2];
  int last_ = 0;
  // Work arrays of step(), kept so that a step allocates nothing: J, J q̇, q̇ − σ, K_D J(q̇ − σ),
  // Yᵀ(q̇ − σ), ΓYᵀ(q̇ − σ), K_D.
  void size_work_arrays();
  MatrixXd J_;
  VectorXd task_velocity_, slip_, damped_, Yt_slip_, adaptation_;
  VectorXd KD_;
  // Γ's diagonal when Γ is diagonal (the case study's Γ, the paper's): eq. (36) then takes p
  // products instead of p² (the same values: the off-diagonal terms are exact zeros). Empty otherwise.
  VectorXd gamma_diagonal_;
};

// K_D of eq. (33) for a task of dimension m: k_D·I₃, or diag(k_D·I₃, k_D,o·I₃).
Eigen::VectorXd damping_diagonal(const ControlGains& gains, int m);

}  // namespace dynreg::control
