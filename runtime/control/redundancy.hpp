#pragma once
// σ, σ̇ of eqs. (34)–(35) for a redundant arm, n > m (issue 11): a generalized inverse plus a
// null-space term that keeps a posture q_P. The inverse is weighted by the model's inertia
// W(q) = B(q, π_W) (π_W fixed: the initial estimate), so that null-space motion and the
// null-space damping below do not accelerate the task (J W⁻¹ Nᵀ = 0, "dynamically consistent"):
//   σ = J#r + N σ_N,   J# = W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹,   N = I − J#J,   σ_N = k_P (q_P − q),
// and σ̇ its exact time derivative along the measured motion (Y(q, q̇, σ, σ̇)π = Bσ̇ + Cσ + g
// needs σ̇ = dσ/dt for the Lyapunov argument), with Ẇ = C + Cᵀ (Christoffel C, property (3)):
//   σ̇ = J̇#r + J#ṙ + Ṅσ_N − k_P N q̇,   J̇# = Ṁ JᵀA⁻¹ + M J̇ᵀA⁻¹ − J#ȦA⁻¹,   M = W⁻¹,
//   Ṁ = −M Ẇ M,   A = J M Jᵀ,   Ȧ = J̇MJᵀ + JṀJᵀ + JMJ̇ᵀ,   Ṅ = −(J̇#J + J#J̇).
// Then Jσ = r and Jσ̇ = ṙ − J̇σ exactly as for n = m, so e = J(q̇ − σ) = ẋ − r is the paper's.
// The controller adds null-space damping −k_N·NᵀWN(q̇ − σ) to eq. (33) (k_N in 1/s: the same
// rate on light and heavy joints). With V's kinetic term ½(q̇ − σ)ᵀB(q̇ − σ) (= ½eᵀB_x e when
// n = m) this adds −k_N|N(q̇ − σ)|²_W ≤ 0 to V̇, and every other step of the proof is unchanged.
// What V does not cover: the posture itself. V → its limit gives q̇ − σ → 0, hence the
// self-motion N q̇ → k_P N(q_P − q), a kinematic loop that settles where N(q_P − q) = 0 (a local
// minimum on the self-motion manifold), not necessarily at q_P; and the decoupling from the
// task is exact only when π_W is the true π.
#include "control/manipulator.hpp"

namespace dynreg::control {

struct PostureTask {
  VectorXd q_posture;  // q_P
  double gain;         // k_P [1/s]
  double damping;      // k_N [1/s] of the null-space damping in eq. (33)
  VectorXd pi_weight;  // π_W of the inertia weighting (the controller sets π̂(0) if empty)
};

struct RedundantReference {
  VectorXd sigma, sigmad;
  MatrixXd null_projector;  // N
  MatrixXd null_metric;     // NᵀWN (the null-space damping is −k_N·NᵀWN(q̇ − σ))
};

// J (m x n, m < n, full row rank), J̇ (m x n) at (q, q̇); r, ṙ (m); W, Ẇ from `arm`.
RedundantReference redundant_reference(const Manipulator& arm, const MatrixXd& J, const MatrixXd& Jdot,
                                       const VectorXd& q, const VectorXd& qd, const VectorXd& r, const VectorXd& rd,
                                       const PostureTask& posture);

}  // namespace dynreg::control
