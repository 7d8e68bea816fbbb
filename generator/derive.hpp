#pragma once
// Stage 3 of the generator pipeline: derive.
// Kinematics and dynamics, linear in the standard parameters theta:
//   B(q) = sum_p B_p theta_p from the kinetic energy of every link (about its reference point)
//          and of every rotor (the paper's model: rotor i on link i-1, spinning at k_ri qd_i);
//   C(q, qd) from the Christoffel symbols of B, so Bdot - 2C is skew-symmetric;
//   g(q) = dU/dq;
//   Y_std(q, qd, sigma, sigmad) with column p = B_p sigmad + C_p sigma + g_p (Slotine-Li form).
// Everything is kept in the model's canonical form, so equal expressions read equal.
#include "model.hpp"

#include <ginac/ginac.h>

#include <vector>

namespace dynreg::gen {

struct Kinematics {
  GiNaC::matrix position{3, 1};             // origin of the last frame, frame 0
  GiNaC::matrix jacobian;                   // 3 x n, position Jacobian of `position`
  GiNaC::matrix geometric_jacobian;         // 6 x n: linear velocity of `position`, then angular
  GiNaC::matrix jacobian_dot_times{3, 1};   // Jdot(q, qd) * v, v = Model-independent symbols below
  std::vector<GiNaC::realsymbol> v;         // the vector multiplying Jdot
};

struct Dynamics {
  // Per standard parameter p (N of them): B_p (n x n), C_p (n x n, depends on qd), g_p (n).
  std::vector<GiNaC::matrix> B, C, g;
  GiNaC::matrix Y_std;     // n x N, Slotine-Li: depends on q, qd, sigma, sigmad
  GiNaC::matrix Y_std_id;  // n x N, sigma = qd, sigmad = qdd
};

Kinematics derive_kinematics(const Model& m);
Dynamics derive_dynamics(const Model& m);

}  // namespace dynreg::gen
