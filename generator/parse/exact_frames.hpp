#pragma once
// Exact rigid-body geometry shared by the robot-file readers and the model: rotations from
// roll-pitch-yaw, frame composition, inertia tensors carried between frames, and the snapping of
// decimal angles and axis components to the exact values they stand for. Everything stays exact
// (GiNaC rationals and algebraic numbers): a decimal such as 1.5707963267949 is within 1e-9 of
// pi/2 and becomes pi/2 (reported), any other angle keeps its exact decimal value and its sine and
// cosine become an exact rational point of the unit circle (exact_sin_cos).
#include <ginac/ginac.h>

#include <array>
#include <string>

namespace dynreg::gen {

using V3 = std::array<GiNaC::ex, 3>;
using M3 = std::array<GiNaC::ex, 9>;  // row-major

// Exact sine and cosine of a constant angle. Multiples of pi/12 and the like come out exact from
// GiNaC (0, 1, sqrt(3)/2 ...). Any other angle (alpha = 0.3) would stay as the opaque constants
// sin(3/10), cos(3/10), whose squares GiNaC cannot see sum to 1 -- base-parameter dependencies
// would be missed. Such an angle is replaced by the exact rational point of the unit circle
// (2t/(1+t^2), (1-t^2)/(1+t^2)) with t = the double nearest tan(angle/2), taken exactly, which
// moves the angle by about one unit in the last place of a double.
void exact_sin_cos(const GiNaC::ex& angle, GiNaC::ex& s, GiNaC::ex& c);

// Tolerances of the snapping (issue 12): a decimal angle within angle_snap_tolerance of a multiple
// of pi/2, an axis component within axis_snap_tolerance of 0, 1 or -1.
constexpr double angle_snap_tolerance = 1e-9;
constexpr double axis_snap_tolerance = 1e-12;

// The exact multiple of pi/2 that `angle` stands for, or `angle` itself. `snapped` tells whether
// the value changed (an exact pi/2 read as pi/2 is not a snap).
GiNaC::ex snap_angle(const GiNaC::ex& angle, bool& snapped);
// 0, 1 or -1 for a component that close, else the component.
GiNaC::ex snap_axis_component(const GiNaC::ex& x, bool& snapped);

// An exactly unit vector for `a`, |a| within unit_axis_tolerance of 1: `a` itself when |a|^2 is
// exactly 1, otherwise the exact rational point of the unit sphere nearest the double projection
// of `a` (moves it by about one unit in the last place). Returns false for a vector that is
// zero or not unit within the tolerance.
constexpr double unit_axis_tolerance = 1e-9;
bool exact_unit_axis(const V3& a, V3& unit);

struct Frame {
  M3 R;  // axes of the frame in the parent frame: x_parent = R x + p
  V3 p;
};
Frame identity_frame();
M3 rotation_rpy(const GiNaC::ex& roll, const GiNaC::ex& pitch, const GiNaC::ex& yaw);  // Rz(yaw) Ry(pitch) Rx(roll)
M3 mat_mul(const M3& A, const M3& B);
M3 transposed(const M3& A);
V3 mat_vec(const M3& A, const V3& v);
Frame compose(const Frame& a, const Frame& b);  // b given in a, a in its parent: b in a's parent

// A rigid body as mass, first moment h = m c and inertia tensor (full, row-major) about the
// origin of the frame it is expressed in. This form adds: the body of several parts is the sum.
struct MassMoments {
  GiNaC::ex mass = 0;
  V3 h{0, 0, 0};
  M3 I{0, 0, 0, 0, 0, 0, 0, 0, 0};
};
// A body of mass m whose centre of mass is at c and whose inertia about c is Ic, all in the axes
// and coordinates of `f`, expressed about the origin of f's parent and in its axes.
MassMoments body_in_parent(const GiNaC::ex& m, const V3& c, const M3& Ic, const Frame& f);
MassMoments operator+(const MassMoments& a, const MassMoments& b);
// Back to the centre of mass: c = h / m and the inertia about c (m = 0: c = 0, inertia as is).
void centre_of_mass_form(const MassMoments& b, V3& c, M3& Ic);

// Exact text of a constant that the robot-file expression language reads back to the same value:
// decimals for rationals with a terminating decimal expansion, p/q otherwise, pi for Pi.
std::string exact_text(const GiNaC::ex& e);

}  // namespace dynreg::gen
