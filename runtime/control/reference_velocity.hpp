#pragma once
// Reference vectors of the parallel force/position controller.
//   Task space, eqs. (11)–(12): r = ẋ_d − λ1·Δx − λ2·∫Δf dt,  ṙ = ẍ_d − λ1·Δẋ − λ2·Δf,
//   with Δx = x − x_d, Δf = f − f_d.
//   Joint space, eqs. (34)–(35): σ = J⁻¹ r,  σ̇ = J⁻¹ (ṙ − J̇ σ).
// J⁻¹ is never formed blindly: the condition number of J is checked first and a near-singular
// Jacobian raises ControlFault(SingularJacobian).
#include "control/control_fault.hpp"
#include "control/manipulator.hpp"
#include "control/trapezoidal_segment.hpp"

namespace dynreg::control {

struct TaskReference {
  Vector3d r = Vector3d::Zero();   // eq. (11)
  Vector3d rd = Vector3d::Zero();  // ṙ, eq. (12)
};

// eqs. (11)–(12). force_integral is ∫₀ᵗ Δf dt.
TaskReference task_reference(const DesiredMotion& desired, const Vector3d& x, const Vector3d& xd,
                             const Vector3d& f, const Vector3d& fd, const Vector3d& force_integral, double lambda1,
                             double lambda2);

struct JointReference {
  VectorXd sigma;       // σ, eq. (34)
  VectorXd sigmad;      // σ̇, eq. (35)
  double condition = 0;  // cond₂(J) at q
};

// 2-norm condition number of a square J (∞ if singular).
double condition_number(const MatrixXd& J);

// eqs. (34)–(35) at (q, q̇). Throws ControlFault(SingularJacobian, t) if J is not square
// (non-redundant case of the paper, m = n = 3) or cond(J) > max_condition.
JointReference joint_reference(const Manipulator& arm, const VectorXd& q, const VectorXd& qd, const MatrixXd& J,
                               const TaskReference& ref, double max_condition, double t);

}  // namespace dynreg::control
