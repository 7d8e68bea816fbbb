#include "regressor_stack.hpp"

#include <stdexcept>

namespace dynreg::ident {

Eigen::MatrixXd stacked_regressor(const RobotModel& r, const std::vector<JointSample>& samples) {
  const int n = r.dof, p = r.num_base;
  Eigen::MatrixXd W(static_cast<Eigen::Index>(samples.size()) * n, p);
  RowMatrix Y(n, p);
  for (size_t s = 0; s < samples.size(); ++s) {
    r.regressor_id(samples[s].q.data(), samples[s].qd.data(), samples[s].qdd.data(), Y.data());
    W.middleRows(static_cast<Eigen::Index>(s) * n, n) = Y;
  }
  return W;
}

Eigen::VectorXd inverse_dynamics(const RobotModel& r, const JointSample& s, const Eigen::VectorXd& pi) {
  RowMatrix Y(r.dof, r.num_base);
  r.regressor_id(s.q.data(), s.qd.data(), s.qdd.data(), Y.data());
  return Y * pi;
}

Eigen::MatrixXd base_map(const RobotModel& r) {
  Eigen::MatrixXd P(r.num_base, r.num_std);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(r.num_std), col(r.num_base);
  for (int k = 0; k < r.num_std; ++k) {
    e[k] = 1;
    r.base_parameters(e.data(), col.data());
    P.col(k) = col;
    e[k] = 0;
  }
  return P;
}

namespace {
// "fc12" with prefix "fc" -> 11 (0-based joint), else -1.
int joint_of(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
  for (size_t i = prefix.size(); i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return -1;
  return std::stoi(name.substr(prefix.size())) - 1;
}
}  // namespace

ParameterRoles parameter_roles(const RobotModel& r, const std::vector<std::string>& names) {
  if (static_cast<int>(names.size()) != r.num_std) throw std::invalid_argument("standard parameter names do not match the robot");
  ParameterRoles roles;
  roles.links = r.dof;
  const size_t N = names.size();
  roles.rotor_joint.assign(N, -1), roles.viscous_joint.assign(N, -1), roles.coulomb_joint.assign(N, -1);
  roles.coulomb_modelled.assign(r.dof, false);
  for (size_t k = 10 * static_cast<size_t>(r.dof); k < N; ++k) {
    roles.rotor_joint[k] = joint_of(names[k], "Im");
    roles.viscous_joint[k] = joint_of(names[k], "fv");
    roles.coulomb_joint[k] = joint_of(names[k], "fc");
    if (roles.coulomb_joint[k] >= 0) roles.coulomb_modelled[roles.coulomb_joint[k]] = true;
  }
  const Eigen::MatrixXd P = base_map(r);
  roles.base_coulomb_joint.assign(r.num_base, -1);
  roles.base_is_friction.assign(r.num_base, false);
  for (int b = 0; b < r.num_base; ++b) {
    int joint = -1;
    bool only_coulomb = true, only_friction = true;
    for (int k = 0; k < r.num_std; ++k) {
      if (P(b, k) == 0) continue;
      only_friction &= roles.viscous_joint[k] >= 0 || roles.coulomb_joint[k] >= 0;
      if (roles.coulomb_joint[k] < 0 || (joint >= 0 && joint != roles.coulomb_joint[k])) only_coulomb = false;
      joint = roles.coulomb_joint[k];
    }
    if (only_coulomb) roles.base_coulomb_joint[b] = joint;
    roles.base_is_friction[b] = only_friction;
  }
  return roles;
}

}  // namespace dynreg::ident
