#pragma once
// Orientation error on SO(3) for the m = 6 task (issue 11), from the unit quaternion (η, ε) of
// the error rotation R_e = R̃ R_dᵀ (base-frame axes), taken with η ≥ 0 (the shorter rotation):
//   e_o = 2ε              (≈ θ·u, the rotation vector, for small errors)
//   ė_o = (ηI − [ε]×) ω   for a constant desired orientation R_d (ω = J_ω q̇)
//   W_o = 4(1 − η) ≥ 0,   Ẇ_o = e_oᵀ ω
// With r_o = −λ1·e_o (the orientation row block of eq. (11), ω_d = 0) and e_ω = ω − r_o, the
// term 2λ1·k_D,o·W_o in V gives 2λ1k_D,o e_oᵀe_ω − 2λ1²k_D,o|e_o|², which with −k_D,o|e_ω|²
// from the kinetic term is −k_D,o|e_ω − λ1e_o|² − λ1²k_D,o|e_o|² ≤ 0: the completion of squares
// of the paper's position term, whatever (ηI − [ε]×).
#include <Eigen/Dense>

namespace dynreg::control {

struct OrientationError {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();        // e_o = 2ε
  Eigen::Matrix3d rate = Eigen::Matrix3d::Identity();  // ηI − [ε]×: ė_o = rate·ω
  double eta = 1.0;                                    // η ≥ 0
  double angle() const;                                // θ = 2 atan2(|ε|, η) [rad]
  double potential() const { return 4.0 * (1.0 - eta); }  // W_o
};

OrientationError orientation_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_desired);

}  // namespace dynreg::control
