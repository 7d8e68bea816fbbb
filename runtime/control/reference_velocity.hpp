#pragma once
// Reference vectors of the parallel force/position controller.
//   Task space, eqs. (11)–(12): r = ẋ_d − λ1·Δx − λ2·∫Δf dt,  ṙ = ẍ_d − λ1·Δẋ − λ2·Δf,
//   with Δx = x − x_d, Δf = f − f_d.
//   Orientation rows (m = 6, constant desired orientation): r_o = −λ1·e_o, ṙ_o = −λ1·ė_o.
//   Joint space, eqs. (34)–(35): σ = J⁻¹ r,  σ̇ = J⁻¹ (ṙ − J̇ σ) for n = m; for n > m the
//   generalized inverse with a posture term of redundancy.hpp.
// J⁻¹ is never formed blindly: the condition number of J is checked first and a near-singular
// Jacobian raises ControlFault(SingularJacobian).
#include "control/control_fault.hpp"
#include "control/orientation_error.hpp"
#include "control/redundancy.hpp"
#include "control/task_frame.hpp"
#include "control/trapezoidal_segment.hpp"

namespace dynreg::control {

struct TaskReference {
  VectorXd r = Vector3d::Zero();   // eq. (11) (m entries)
  VectorXd rd = Vector3d::Zero();  // ṙ, eq. (12)
};

// eqs. (11)–(12). force_integral is ∫₀ᵗ Δf dt.
TaskReference task_reference(const DesiredMotion& desired, const Vector3d& x, const Vector3d& xd,
                             const Vector3d& f, const Vector3d& fd, const Vector3d& force_integral, double lambda1,
                             double lambda2);
// The same into the first 3 rows of `out` (sized 3 if it has fewer; rows 3-5, if any, are left
// for add_orientation): no allocation once it has its size (the control step).
void task_reference(const DesiredMotion& desired, const Vector3d& x, const Vector3d& xd, const Vector3d& f,
                    const Vector3d& fd, const Vector3d& force_integral, double lambda1, double lambda2,
                    TaskReference& out);

// The 6-dimensional reference: the position rows of eqs. (11)–(12) and the orientation rows
// r_o = −λ1·e_o, ṙ_o = −λ1·(ηI − [ε]×)ω.
TaskReference with_orientation(const TaskReference& position_rows, const OrientationError& e, const Vector3d& omega,
                               double lambda1);
// The same in place: `ref` holds the position rows (3) and gets the orientation rows (6).
void add_orientation(TaskReference& ref, const OrientationError& e, const Vector3d& omega, double lambda1);

struct JointReference {
  VectorXd sigma;           // σ, eq. (34)
  VectorXd sigmad;          // σ̇, eq. (35)
  double condition = 0;     // cond₂(J) at q
  MatrixXd null_projector;  // N = I − J#J when n > m (empty when n = m)
  MatrixXd null_metric;     // NᵀWN when n > m (redundancy.hpp)
};

// 2-norm condition number of J (∞ if rank deficient).
double condition_number(const MatrixXd& J);

// eqs. (34)–(35) at (q, q̇) for the task `frame`, J = frame.jacobian(q): J⁻¹ when n = m, the
// generalized inverse with `posture` (redundancy.hpp) when n > m. Throws
// ControlFault(SingularJacobian, t) if cond(J) > max_condition; std::invalid_argument if J has
// more rows than columns.
JointReference joint_reference(const TaskFrame& frame, const VectorXd& q, const VectorXd& qd, const MatrixXd& J,
                               const TaskReference& ref, const PostureTask& posture, double max_condition, double t);
// The same into `out`: for n = m no allocation once it has its size (the control step).
void joint_reference(const TaskFrame& frame, const VectorXd& q, const VectorXd& qd, const MatrixXd& J,
                     const TaskReference& ref, const PostureTask& posture, double max_condition, double t,
                     JointReference& out);
// The paper's case: the position task (m = 3) of a 3-joint arm.
JointReference joint_reference(const Manipulator& arm, const VectorXd& q, const VectorXd& qd, const MatrixXd& J,
                               const TaskReference& ref, double max_condition, double t);

}  // namespace dynreg::control
