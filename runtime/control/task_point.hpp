#pragma once
// The gravity vector g0 and the place of the task point x (origin of the last frame, the
// generated position()) in the last link's standard-parameter coordinates, identified from the
// generated code alone (the C ABI has neither g0 nor the inertial-reference convention).
// A unit point mass at x has B = J_vᵀJ_v and g = −J_vᵀ g0. In standard parameters it is the
// block (1, c, I) of link n, c = x relative to link n's inertial reference point in frame-n
// axes (c = 0 for inertial_reference: own_frame; the offset of frame n from frame n−1 for
// previous_frame), I = |c|²1 − ccᵀ. With q̇ = σ = 0, Y_std(q, 0, 0, σ̇)θ = B(q)σ̇ + g(q), so the
// link-n columns Y_m, Y_c, Y_I give equations LINEAR in the unknowns (c, I, g0):
//   Y_m + Y_c·c + Y_I·I + J_vᵀ g0 = J_vᵀJ_v σ̇      for σ̇ = 0, e_1, ..., e_n,
// stacked over a fixed set of configurations and solved by least squares. Gravity alone leaves
// c undetermined along directions it cannot see (the SMART-3's joint axes); the inertia pins
// them. Combinations of I the dynamics cannot see stay free: only c and g0 must be determined.
#include "control/manipulator.hpp"

namespace dynreg::control {

struct TaskPoint {
  Vector3d gravity;  // g0 [m/s²] in frame 0, as in the robot file
  Vector3d offset;   // c [m]: x relative to link n's inertial reference point, frame-n axes
};

// Throws std::runtime_error if the system is rank deficient (e.g. every axis parallel to g0) or
// its residual is not at rounding level (the generated gravity is not that of a rigid chain).
TaskPoint identify_task_point(const Manipulator& arm);

}  // namespace dynreg::control
