#pragma once
// The plant: the arm B(q)q̈ + C(q, q̇)q̇ + g(q) (+ friction, where the robot has it) = τ − Jᵀ(q) f
// in contact with the compliant plane of eqs. (13)–(14), evaluated with the generated model and
// the TRUE parameters π (payload included): q̈ by the generated forward_dynamics. Fixed-step classical Runge–Kutta (RK4) with `substeps` steps inside each control
// period; τ is held constant over the period (zero-order hold). Contact may be lost and
// regained: f is evaluated at every RK4 stage, so the kink of f at nᵀ(x − x0) = 0 costs only a
// local loss of order, which the substeps keep below the stated tolerance.
#include <functional>

#include "control/compliant_plane.hpp"
#include "control/manipulator.hpp"

namespace dynreg::control {

struct ArmState {
  VectorXd q, qd;
};

class ContactSimulator {
 public:
  // pi_true: base parameters of the real arm (payload included). substeps ≥ 1.
  ContactSimulator(const Manipulator& arm, VectorXd pi_true, CompliantPlane plane, int substeps);

  void reset(const ArmState& s, double t = 0.0);
  // Advances by dt with τ held constant. Throws std::runtime_error if the state becomes
  // non-finite or B(q) is not positive definite.
  void advance(const VectorXd& tau, double dt);

  // Optional: the plane's rest point as a function of time (e.g. a surface that recedes, to
  // exercise contact loss mid-sliding). Default: constant plane.x0.
  void set_plane_motion(std::function<Vector3d(double)> x0_of_t) { x0_of_t_ = std::move(x0_of_t); }
  CompliantPlane plane_at(double t) const;

  // q̈ from the forward dynamics at (t, q, q̇) and τ.
  VectorXd acceleration(double t, const VectorXd& q, const VectorXd& qd, const VectorXd& tau) const;

  const ArmState& state() const { return state_; }
  double time() const { return t_; }
  Vector3d position() const { return arm_.position(state_.q); }
  Vector3d contact_force() const { return plane_at(t_).force(position()); }  // f, eqs. (13)–(14)
  // Total energy: ½q̇ᵀBq̇ + U(q) − U(q_ref) + ½k·(penetration)² (q_ref: the reset state).
  double energy() const;

  const VectorXd& pi_true() const { return pi_; }
  int substeps() const { return substeps_; }
  const Manipulator& arm() const { return arm_; }

 private:
  const Manipulator& arm_;
  VectorXd pi_;
  CompliantPlane plane_;
  int substeps_;
  std::function<Vector3d(double)> x0_of_t_;
  ArmState state_;
  VectorXd q_ref_;
  double t_ = 0.0;
};

}  // namespace dynreg::control
