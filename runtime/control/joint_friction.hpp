#pragma once
// The model's joint friction, τ_f,j = f_v,j q̇_j + f_c,j sign(q̇_j) + f_o,j (sign(0) = 0), with the
// coefficients read from the base parameters π: a friction coefficient is a base parameter by
// itself (π_k = θ of fv<j>, fc<j> or fo<j>), which the generated standard-parameter layout and
// base map say (RobotModel::standard_parameter_layout, base_map); nothing is parsed from names.
// What the momentum observer needs besides B, g and Cᵀq̇: the generated functions give friction
// only inside τ = Y π.
#include <Eigen/Dense>
#include <vector>

#include "robot_model.hpp"

namespace dynreg::control {

class JointFriction {
 public:
  // std::invalid_argument if a friction coefficient of the layout is not a base parameter by itself.
  explicit JointFriction(const RobotModel& model);
  // τ_f for the rates qd and the base parameters pi into tau_f (resized to n; no allocation once sized).
  void torques(const Eigen::VectorXd& qd, const Eigen::VectorXd& pi, Eigen::VectorXd& tau_f) const;
  bool any() const { return any_; }

 private:
  std::vector<int> viscous_, coulomb_, offset_;  // per joint: the index in π, or -1
  bool any_ = false;
};

}  // namespace dynreg::control
