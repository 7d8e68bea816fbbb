#pragma once
// The Lyapunov function of eq. (31):
//   V = ½ zᵀ [[B_x, O, 0], [O, 2λ1k_D I, 2λ2k_D n], [0ᵀ, 2λ2k_D nᵀ, 2λ1λ2k_D/k]] z + ½ θ̃ᵀΓ⁻¹θ̃,
//   z = (eᵀ, sᵀ, h)ᵀ, e = ẋ − r = J(q̇ − σ), s = x − x_∞ (x_∞ = x_e of eq. (15)),
//   h = nᵀ(∫Δf dt + (λ1/λ2) d), d = n nᵀ(f_d/k + x0 − x_d)   (eqs. (19)–(24)).
// It is an analysis quantity: B_x, k, n, x0 are the TRUE ones (arm with payload, real plane).
// V̇ ≤ 0 (eq. (32)) holds while contact is kept, f_d is constant and nᵀẋ_d = 0.
#include "control/compliant_plane.hpp"
#include "control/force_position_controller.hpp"

namespace dynreg::control {

struct LyapunovTerms {
  double kinetic = 0;     // ½ eᵀ B_x e
  double position = 0;    // ½ [s; h]ᵀ M [s; h] (force/position part)
  double parameter = 0;   // ½ θ̃ᵀ Γ⁻¹ θ̃ (0 in known-parameter mode: Γ⁻¹ undefined)
  double V = 0;
  Vector3d e, s;
  double h = 0;
};

// From one control sample (the controller's own r, ∫Δf, f_d, x_d) and the truth.
LyapunovTerms lyapunov(const Manipulator& arm, const ControlStep& step, const ControlGains& gains,
                       const CompliantPlane& true_plane, const VectorXd& pi_true);

}  // namespace dynreg::control
