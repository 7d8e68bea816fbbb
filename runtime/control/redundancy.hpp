#pragma once
// σ, σ̇ of eqs. (34)–(35) for a redundant arm, n > m (issue 11): a generalized inverse plus a
// null-space term that keeps a posture q_P,
//   σ = J⁺r + N σ_N,   J⁺ = Jᵀ(JJᵀ)⁻¹,   N = I − J⁺J,   σ_N = k_P (q_P − q),
// and σ̇ its exact time derivative along the measured motion (Y(q, q̇, σ, σ̇)π = Bσ̇ + Cσ + g
// needs σ̇ = dσ/dt for the Lyapunov argument):
//   σ̇ = J̇⁺r + J⁺ṙ + Ṅσ_N − k_P N q̇,   J̇⁺ = J̇ᵀA⁻¹ − J⁺ȦA⁻¹,   A = JJᵀ,   Ȧ = J̇Jᵀ + JJ̇ᵀ,
//   Ṅ = −(J̇⁺J + J⁺J̇).
// Then Jσ = r and Jσ̇ = ṙ − J̇σ exactly as for n = m, so e = J(q̇ − σ) = ẋ − r is the paper's.
// The controller adds null-space damping −k_N N(q̇ − σ) to eq. (33); with V's kinetic term
// ½(q̇ − σ)ᵀB(q̇ − σ) (= ½eᵀB_x e when n = m) this adds −k_N|N(q̇ − σ)|² ≤ 0 to V̇, and every other
// step of the proof is unchanged. What V does not cover: the posture itself. V → its limit gives
// q̇ − σ → 0, hence the self-motion N q̇ → k_P N(q_P − q), a kinematic loop that settles where
// N(q_P − q) = 0 (a local minimum of |q − q_P| on the self-motion manifold), not necessarily q_P.
#include "control/manipulator.hpp"

namespace dynreg::control {

struct PostureTask {
  VectorXd q_posture;  // q_P
  double gain;         // k_P [1/s]
  double damping;      // k_N of the null-space damping in eq. (33)
};

struct RedundantReference {
  VectorXd sigma, sigmad;
  MatrixXd null_projector;  // N
};

// J (m x n, m < n, full row rank), J̇ (m x n) at (q, q̇); r, ṙ (m).
RedundantReference redundant_reference(const MatrixXd& J, const MatrixXd& Jdot, const VectorXd& q, const VectorXd& qd,
                                       const VectorXd& r, const VectorXd& rd, const PostureTask& posture);

}  // namespace dynreg::control
