#pragma once
// The task coordinates of the controller (section 5), of dimension m ≤ n, over any generated arm:
//   m = 3 (TaskKind::Position): x = position(q), the origin of the last frame; J = ∂x/∂q (3 x n),
//     the paper's case.
//   m = 6 (TaskKind::PositionOrientation): x and the orientation of the last link relative to
//     its orientation at a reference configuration q_ref, by the product of exponentials
//       R̃(q) = R(q) R(q_ref)ᵀ = exp([ω₁]×(q₁ − q_ref,1)) ··· exp([ωₙ]×(qₙ − q_ref,n)),
//     ω_i the axis of joint i at q_ref (the angular rows of the generated geometric Jacobian at
//     q_ref; zero for a prismatic joint). The generated code has no R(q); R̃ needs only the
//     axes, and a tool that keeps "the orientation it has at the start" needs nothing else.
//     J = [J_v; J_ω] (the geometric Jacobian, ω = J_ω q̇) and, since axis i is carried by links
//     1..i−1,   J̇_ω v = Σ_i v_i (Σ_{j<i} q̇_j ω_j(q)) × ω_i(q).
#include "control/manipulator.hpp"

namespace dynreg::control {

enum class TaskKind { Position, PositionOrientation };
inline int task_dimension(TaskKind k) { return k == TaskKind::Position ? 3 : 6; }
inline const char* to_string(TaskKind k) { return k == TaskKind::Position ? "position" : "position_orientation"; }

class TaskFrame {
 public:
  // q_ref: the configuration at which R̃ = I (used only for PositionOrientation). Throws
  // std::invalid_argument if m > n.
  TaskFrame(const Manipulator& arm, TaskKind kind, const VectorXd& q_ref);

  TaskKind kind() const { return kind_; }
  int dim() const { return task_dimension(kind_); }  // m
  const Manipulator& arm() const { return arm_; }

  Vector3d position(const VectorXd& q) const { return arm_.position(q); }
  Eigen::Matrix3d orientation(const VectorXd& q) const;                        // R̃(q)
  MatrixXd jacobian(const VectorXd& q) const;                                  // J (m x n)
  VectorXd jacobian_dot_times(const VectorXd& q, const VectorXd& qd, const VectorXd& v) const;  // J̇ v (m)
  // The same into outputs the caller keeps (J resized to m x n; Jdv of size m, else
  // std::invalid_argument). `J` = jacobian(q), which the m = 6 rows need: given, nothing is
  // allocated (the control step has it already).
  void jacobian(const VectorXd& q, MatrixXd& J) const;
  void jacobian_dot_times(const VectorXd& q, const VectorXd& qd, const VectorXd& v, const MatrixXd& J,
                          Eigen::Ref<VectorXd> Jdv) const;
  MatrixXd jacobian_dot(const VectorXd& q, const VectorXd& qd) const;          // J̇ (m x n)

 private:
  const Manipulator& arm_;
  TaskKind kind_;
  VectorXd q_ref_;
  MatrixXd axes_;  // ω_i at q_ref (3 x n)
};

}  // namespace dynreg::control
