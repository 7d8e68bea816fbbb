#pragma once
// Eigen view of a generated robot (RobotModel, the C ABI of generated/<robot>/<robot>.h).
// Everything the runtime knows about the arm's dynamics goes through this class, so the
// controller, the simulator and the tests are generic over the robot.
#include <Eigen/Dense>
#include <string>

#include "robot_model.hpp"

namespace dynreg::control {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

class Manipulator {
 public:
  explicit Manipulator(const RobotModel& model);

  const RobotModel& model() const { return model_; }
  const char* name() const { return model_.name; }
  int dof() const { return model_.dof; }         // n
  int num_base() const { return model_.num_base; }  // p
  int num_std() const { return model_.num_std; }    // N

  // Y(q, q̇, σ, σ̇) (n x p): B(q)σ̇ + C(q, q̇)σ + g(q) = Y π (the regressor of eq. (33)).
  MatrixXd regressor(const VectorXd& q, const VectorXd& qd, const VectorXd& sigma,
                     const VectorXd& sigmad) const;
  // Y π (n) and Yᵀ v (p) through the model's fused products (RobotModel::regressor_times, ...).
  VectorXd regressor_times(const VectorXd& q, const VectorXd& qd, const VectorXd& sigma, const VectorXd& sigmad,
                           const VectorXd& pi) const;
  VectorXd regressor_transpose_times(const VectorXd& q, const VectorXd& qd, const VectorXd& sigma,
                                     const VectorXd& sigmad, const VectorXd& v) const;
  // The same into outputs the caller keeps: no allocation once they have their size (the control
  // step, force_position_controller.hpp). An output must not be one of the inputs (the generated
  // code reads its inputs while it writes).
  void regressor_times(const VectorXd& q, const VectorXd& qd, const VectorXd& sigma, const VectorXd& sigmad,
                       const VectorXd& pi, VectorXd& tau) const;
  void regressor_transpose_times(const VectorXd& q, const VectorXd& qd, const VectorXd& sigma, const VectorXd& sigmad,
                                 const VectorXd& v, VectorXd& w) const;
  VectorXd base_parameters(const VectorXd& theta) const;  // π = P θ
  VectorXd nominal_standard_parameters() const;           // θ of the robot file (no payload)

  MatrixXd mass_matrix(const VectorXd& q, const VectorXd& pi) const;                         // B(q)
  MatrixXd coriolis_matrix(const VectorXd& q, const VectorXd& qd, const VectorXd& pi) const;  // C(q, q̇)
  VectorXd gravity(const VectorXd& q, const VectorXd& pi) const;                             // g(q)
  // q̈ = B⁻¹(τ − C q̇ − g − friction) by the generated forward_dynamics into qdd (resized to n);
  // false, qdd unchanged, when B(q) is not positive definite.
  bool forward_dynamics(const VectorXd& q, const VectorXd& qd, const VectorXd& tau, const VectorXd& pi, VectorXd& qdd) const;

  Vector3d position(const VectorXd& q) const;   // x: origin of the last frame
  MatrixXd jacobian(const VectorXd& q) const;   // J (3 x n), ẋ = J q̇
  Vector3d jacobian_dot_times(const VectorXd& q, const VectorXd& qd, const VectorXd& v) const;  // J̇ v
  MatrixXd jacobian_dot(const VectorXd& q, const VectorXd& qd) const;  // J̇ (3 x n), column by column
  // [J; J_ω] (6 x n): linear velocity of x (rows 0-2), angular velocity of the last link (rows 3-5).
  MatrixXd geometric_jacobian(const VectorXd& q) const;
  // J and [J; J_ω] into a matrix the caller keeps (as regressor_times above; no allocation for up
  // to 32 joints).
  void jacobian(const VectorXd& q, MatrixXd& J) const;
  void geometric_jacobian(const VectorXd& q, MatrixXd& J) const;

  double kinetic_energy(const VectorXd& q, const VectorXd& qd, const VectorXd& pi) const;
  // Potential energy U(q) − U(q_ref), as the line integral of g(q) = ∂U/∂q along the straight
  // segment q_ref → q (g is a gradient, so the path does not matter). The ABI has no U(q);
  // composite Gauss–Legendre quadrature makes this exact to rounding for this smooth g.
  double potential_energy(const VectorXd& q, const VectorXd& pi, const VectorXd& q_ref) const;

  // Joint position with position(q) = x, by damped Newton iterations from q_guess (which picks
  // the branch, e.g. elbow up; for n > 3 the minimum-norm steps stay near q_guess in the
  // self-motion). Throws std::runtime_error if it does not converge to tol.
  VectorXd inverse_kinematics(const Vector3d& x, const VectorXd& q_guess, double tol = 1e-12) const;

 private:
  RobotModel model_;
};

}  // namespace dynreg::control
