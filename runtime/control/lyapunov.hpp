#pragma once
// The Lyapunov function of eq. (31), in its joint-space form (equal to the paper's for n = m):
//   V = ½ s_qᵀ B(q) s_q + ½ [s; h]ᵀ [[2λ1k_D I, 2λ2k_D n], [2λ2k_D nᵀ, 2λ1λ2k_D/k]] [s; h]
//       + 2λ1·k_D,o·W_o + ½ π̃ᵀΓ⁻¹π̃,
//   s_q = q̇ − σ (so e = J s_q = ẋ − r and ½ s_qᵀBs_q = ½ eᵀB_x e when J is square),
//   s = x − x_∞ (x_∞ = x_e of eq. (15)), h = nᵀ(∫Δf dt + (λ1/λ2) d), d = n nᵀ(f_d/k + x0 − x_d)
//   (eqs. (19)–(24)); W_o = 4(1 − η) the orientation term of orientation_error.hpp (m = 6 only).
// It is an analysis quantity: B, k, n, x0 are the TRUE ones (arm with payload, real plane).
// V̇ ≤ 0 (eq. (32)) holds while contact is kept, f_d is constant and nᵀẋ_d = 0.
#include "control/compliant_plane.hpp"
#include "control/force_position_controller.hpp"

namespace dynreg::control {

struct LyapunovTerms {
  double kinetic = 0;      // ½ s_qᵀ B s_q
  double position = 0;     // ½ [s; h]ᵀ M [s; h] (force/position part)
  double orientation = 0;  // 2λ1 k_D,o W_o (m = 6)
  double parameter = 0;    // ½ π̃ᵀ Γ⁻¹ π̃ (0 in known-parameter mode: Γ⁻¹ undefined)
  double V = 0;
  VectorXd e;              // e = J(q̇ − σ) = ẋ − r (m)
  Vector3d s;
  double h = 0;
};

// From one control sample (the controller's own r, ∫Δf, f_d, x_d) and the truth.
LyapunovTerms lyapunov(const TaskFrame& frame, const ControlStep& step, const ControlGains& gains,
                       const CompliantPlane& true_plane, const VectorXd& pi_true);
// The paper's case (position task).
LyapunovTerms lyapunov(const Manipulator& arm, const ControlStep& step, const ControlGains& gains,
                       const CompliantPlane& true_plane, const VectorXd& pi_true);

}  // namespace dynreg::control
