#pragma once
// The robot's regressors over a whole trajectory, and what each parameter is, read from the
// generated C ABI only (runtime/robot_model.hpp):
//
//   W = [Y(q(t_1), qd(t_1), qdd(t_1)); ...; Y(q(t_S), ...)]   (S n x p, row s n + j = joint j at t_s)
//   P (p x N): pi = P theta, column k = base_parameters(e_k) (the map is linear)
//
// Standard-parameter roles come from the names (m1..Izz1 per link, Im<j>, fv<j>, fc<j>: the
// order contract of README "Standard parameter order").
#include "fourier.hpp"
#include "robot_model.hpp"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace dynreg::ident {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Eigen::MatrixXd stacked_regressor(const RobotModel& robot, const std::vector<JointSample>& samples);
// Inverse dynamics tau = Y(q, qd, qdd) pi at one sample.
Eigen::VectorXd inverse_dynamics(const RobotModel& robot, const JointSample& s, const Eigen::VectorXd& pi);
Eigen::MatrixXd base_map(const RobotModel& robot);

struct ParameterRoles {
  int links = 0;                     // 10 standard parameters each, first in theta
  std::vector<int> rotor_joint;      // theta index -> joint (0-based) of Im<j>, -1 otherwise
  std::vector<int> viscous_joint;    // theta index -> joint of fv<j>, -1 otherwise
  std::vector<int> coulomb_joint;    // theta index -> joint of fc<j>, -1 otherwise
  std::vector<int> base_coulomb_joint;  // base index -> joint if pi_b is a Coulomb coefficient only
  std::vector<bool> base_is_friction;   // base index: pi_b is a friction coefficient only
  std::vector<bool> coulomb_modelled;   // per joint
};
ParameterRoles parameter_roles(const RobotModel& robot, const std::vector<std::string>& standard_names);

}  // namespace dynreg::ident
