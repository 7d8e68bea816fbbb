#pragma once
// The generalized-momentum observer (De Luca & Mattone 2003; De Luca, Albu-Schäffer, Haddadin &
// Hirzinger 2006): the external joint torque τ_ext estimated without q̈ and without a force
// sensor, from the generated B(q), g(q) and C(q, q̇)ᵀq̇ (coriolis_transpose_times) and the
// model's friction τ_f (joint_friction.hpp), any arm:
//     p = B(q) q̇,   ṗ = τ + Cᵀ(q, q̇) q̇ − g(q) − τ_f(q̇) + τ_ext        (Ḃ = C + Cᵀ),
//     r(t) = K (p(t) − p(0) − ∫₀ᵗ (τ + Cᵀq̇ − g − τ_f + r) ds)   ⇒   ṙ = K (τ_ext − r):
// r follows τ_ext as a first-order lag of time constant 1/K_j, joint by joint.
// Discrete time, samples t_0, t_1, ... of any spacing Δ_k = t_k − t_{k−1}:
//     I_k = I_{k−1} + Δ_k (ū_k + r_{k−1}),   r_k = K (p_k − p_0 − I_k),
// ū_k the mean over the interval of u = τ + Cᵀq̇ − g − τ_f: the trapezoid (u_{k−1} + u_k)/2 for
// the model's terms and for a sampled τ (a log of measured torques), or the τ held over the
// interval (a controller's command under zero-order hold, exact). Then r_k − r_{k−1} ≈
// K Δ_k (τ_ext − r_{k−1}): stable, without overshoot, for K_j Δ_k ≤ 1, which update() checks.
// With the exact model and no external torque r is the quadrature error alone, O(Δ²).
// The external force on the arm, τ_ext = Jᵀ F: F̂ = (Jᵀ)⁺ r = (J Jᵀ)⁻¹ J r for an m × n Jacobian of
// full row rank (m = 3: the position Jacobian, F a force at its point; m = 6: the geometric
// Jacobian, F a force and a moment). Nothing allocates once the first update has sized the work
// arrays (and external_force its own for one m).
#include <Eigen/Dense>

#include "control/joint_friction.hpp"

namespace dynreg::control {

using Eigen::MatrixXd;
using Eigen::VectorXd;

enum class TorqueSignal {
  sampled,  // update(t, q, q̇, τ, π): τ measured at the sample, trapezoid between samples
  held      // update(t, q, q̇, π), then hold(τ): a command, held until the next sample
};

class MomentumObserver {
 public:
  // gain: K_j > 0 per joint [1/s] (std::invalid_argument otherwise, or if the model lacks
  // coriolis_transpose_times).
  MomentumObserver(const RobotModel& model, VectorXd gain, TorqueSignal torque);

  // The next update() starts again: r = 0 there, p_0 its momentum.
  void reset() { started_ = false; }
  // One sample: time t, q, q̇ and the model's base parameters π, and for TorqueSignal::sampled the
  // torque measured at t; for TorqueSignal::held the command is the one given to hold() after the
  // previous sample. Returns r at t. std::invalid_argument for the other mode's call (or a held
  // observer given no command since its last sample); std::runtime_error if t does not increase,
  // if K_j Δ > 1, or if an input or r is not finite (the observer is then unchanged).
  const VectorXd& update(double t, const VectorXd& q, const VectorXd& qd, const VectorXd& tau, const VectorXd& pi);
  const VectorXd& update(double t, const VectorXd& q, const VectorXd& qd, const VectorXd& pi);
  // TorqueSignal::held: the command applied from the last update's sample to the next one.
  void hold(const VectorXd& tau);
  const VectorXd& residual() const { return r_; }
  const VectorXd& momentum() const { return p_; }
  bool started() const { return started_; }
  const VectorXd& gain() const { return K_; }

  // F̂ = (Jᵀ)⁺ r into F (size m). False, F untouched, if J Jᵀ is not positive definite (J loses rank).
  bool external_force(const MatrixXd& J, VectorXd& F) const;

 private:
  void model_terms(const VectorXd& q, const VectorXd& qd, const VectorXd& pi, VectorXd& m);
  // tau: the sampled torque, or the held command (tau_prev_, null before the first sample).
  const VectorXd& advance(double t, const VectorXd& q, const VectorXd& qd, const VectorXd* tau, const VectorXd& pi);
  const RobotModel& model_;
  JointFriction friction_;
  VectorXd K_;
  TorqueSignal torque_;
  bool started_ = false;
  double t_ = 0;
  bool held_given_ = false;  // held: hold() called since the last sample
  VectorXd p_, p0_, integral_, r_, terms_prev_, tau_prev_;  // the state (tau_prev_: sampled at, or held since, the last sample)
  VectorXd terms_, work_, integral_next_, p_next_, r_next_;  // work arrays of one update
  MatrixXd B_;
};

}  // namespace dynreg::control
