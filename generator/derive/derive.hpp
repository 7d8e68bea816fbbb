#pragma once
// Stage 3 of the generator pipeline: derive.
// Every function of the C ABI as a straight-line program obtained by a recursive formulation,
// over the standard parameters theta (the next stage expresses them in the base parameters):
//   kinematics           forward composition of the joint transforms (derive_kinematics.cpp);
//   regressors           recursive Newton-Euler per standard parameter, Slotine-Li form by
//                        symmetrization (derive_motion.hpp), Y^T v by virtual power
//                        (derive_regressor.cpp);
//   tau, Y theta, C, g   recursive Newton-Euler with the parameters as symbols (derive_rnea.cpp);
//   C^T v                a velocity pass and a spatial wrench pass (derive_rnea.cpp);
//   B                    composite rigid bodies (derive_crba.cpp);
//   Y_x, sigma = J^-1 r  the task-space regressor of a non-redundant arm (derive_task.cpp);
//   dY                   the tangent of Y_id: its program differentiated step by step
//                        (tangent_program, program.hpp; derive_regressor.cpp).
// Nothing is derived from the Lagrangian: no energy is expanded, and the one derivative is taken
// of the recursion's steps, never of expanded expressions.
#include "model.hpp"
#include "program.hpp"

#include <map>
#include <string>
#include <vector>

namespace dynreg::gen {

// The task-space functions of a non-redundant arm, J square (m = n): m = 3, the position of the
// last frame's origin (n = 3), or m = 6, that position and the last link's orientation with the
// geometric Jacobian (n = 6). Their programs (task_regressor: Y_x = J^-T Y(q, qd, sigma, sigmad),
// m x N, "Yx[i*N + j]", over pi after reduce; task_velocity: sigma = J^-1 r) both check |det J|
// first (the step named `det`) and use its reciprocal, the input symbol inv_det, after the check.
struct TaskShape {
  int m = 0;  // 0: not derived, `absent` says why
  std::string absent;
};

// Every function of the C ABI table (abi_table.hpp) as a program over theta, keyed by the
// function's name; outputs are listed row-major, a regressor's with one column per standard
// parameter (lhs "Y[i*N + j]"): "regressor" and "regressor_std" are both Y_std(q, qd, sigma,
// sigmad), "regressor_id" is Y_std(q, qd, qd, qdd), "regressor_transpose_times" Y_std^T v (N);
// reduce expresses them in pi. base_parameters and nominal_standard_parameters are reduce's own.
struct DerivedPrograms {
  std::vector<SharedPart> parts;  // included by the programs below; printed once each
  std::map<std::string, Program> programs;
  // The symbols of every array argument of the table, by argument name ("q" -> q1..qn; "r" has
  // six, of which m are used), and of a status check's reciprocal ("inv_det").
  std::map<std::string, std::vector<GiNaC::realsymbol>> arguments;
  TaskShape task;
  const Program& program(const std::string& name) const;  // std::logic_error if not derived
};

// The symbols of the inputs that are not the model's own: v of Y^T v and of Jdot v.
struct ExtraInputs {
  std::vector<GiNaC::realsymbol> v;
  std::vector<GiNaC::realsymbol> dq, dqd, dqdd;  // a direction of (q, qd, qdd): the regressor's tangent
  std::vector<GiNaC::realsymbol> r, rd;  // task references r, rd (6 symbols; m are used)
  GiNaC::realsymbol inv_det{"inv_det"};  // 1 / det J, computed after the determinant check
};

ExtraInputs extra_inputs(const Model& m);  // v1..vn, r1..r6, rd1..rd6, inv_det
DerivedPrograms derive_programs(const Model& m, const ExtraInputs& in);

// The individual derivations (one file each). `sl` and `id` are the Slotine-Li and the
// inverse-dynamics forward passes, derived once and included by every program of those rates.
struct SharedPass;
void derive_kinematics(const Model& m, const ExtraInputs& in, DerivedPrograms& out);
void derive_regressors(const Model& m, const ExtraInputs& in, const SharedPass& sl, const SharedPass& id, DerivedPrograms& out);
void derive_rnea(const Model& m, const ExtraInputs& in, const SharedPass& sl, const SharedPass& id, DerivedPrograms& out);
void derive_crba(const Model& m, DerivedPrograms& out);
void derive_task(const Model& m, const ExtraInputs& in, DerivedPrograms& out);

}  // namespace dynreg::gen
