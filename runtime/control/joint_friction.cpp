#include "control/joint_friction.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace dynreg::control {

namespace {

// The row of P whose only entry is theta_col with coefficient 1, or -1 if there is none.
int base_parameter_of(const RobotModel& m, int col) {
  int row = -1;
  for (int e = 0; e < m.num_base_map_entries; ++e) {
    const dynreg_base_map_entry& b = m.base_map[e];
    if (b.col != col) continue;
    if (row >= 0 || b.value != 1.0) return -1;
    row = b.row;
  }
  if (row < 0) return -1;
  for (int e = 0; e < m.num_base_map_entries; ++e)
    if (m.base_map[e].row == row && m.base_map[e].col != col) return -1;
  return row;
}

}  // namespace

JointFriction::JointFriction(const RobotModel& m) : viscous_(m.dof, -1), coulomb_(m.dof, -1), offset_(m.dof, -1) {
  for (int k = 0; k < m.num_std; ++k) {
    const dynreg_standard_parameter& t = m.standard_parameter_layout[k];
    std::vector<int>* of = t.kind == DYNREG_THETA_VISCOUS  ? &viscous_
                           : t.kind == DYNREG_THETA_COULOMB ? &coulomb_
                           : t.kind == DYNREG_THETA_OFFSET  ? &offset_
                                                            : nullptr;
    if (!of) continue;
    const int row = base_parameter_of(m, k);
    if (row < 0 || t.index < 0 || t.index >= m.dof)
      throw std::invalid_argument(fmt::format("{}: friction parameter {} is not a base parameter by itself", m.name,
                                              m.standard_parameter_names[k]));
    (*of)[t.index] = row;
    any_ = true;
  }
}

void JointFriction::torques(const Eigen::VectorXd& qd, const Eigen::VectorXd& pi, Eigen::VectorXd& tau_f) const {
  const int n = static_cast<int>(viscous_.size());
  tau_f.setZero(n);
  for (int j = 0; j < n; ++j) {
    if (viscous_[j] >= 0) tau_f[j] += pi[viscous_[j]] * qd[j];
    if (coulomb_[j] >= 0) tau_f[j] += pi[coulomb_[j]] * (qd[j] > 0 ? 1.0 : qd[j] < 0 ? -1.0 : 0.0);
    if (offset_[j] >= 0) tau_f[j] += pi[offset_[j]];
  }
}

}  // namespace dynreg::control
