#pragma once
// Stage 2 of the generator pipeline: model.
// Turns a RobotDescription into symbols and frames: joint variables, the standard-parameter
// ordering, and every frame's rotation and origin as exact expressions.
//
// Coordinates. Revolute joints enter only through sines and cosines of "angle variables"
// phi_k = sum_j L_kj q_j. Consecutive parallel revolute axes are merged into one absolute angle
// (q2 + q3 for the SMART-3), so the angle sums of parallel axes are computed once and directly.
// L is triangular with +-1 on the diagonal, so phi is just another set of independent
// coordinates: s_k, c_k are then independent except for s_k^2 + c_k^2 = 1, and reducing every
// s_k^e (e >= 2) with it gives a canonical form in which an expression is zero iff it reads 0.
// That is what lets the base parameters be decided exactly, with no floating-point threshold.
#include "parse.hpp"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace dynreg::gen {

struct AngleVar {
  GiNaC::realsymbol s, c;  // sin(phi), cos(phi)
  std::vector<int> coeff;  // phi = sum_j coeff[j] * q_j
};

struct Frame {
  GiNaC::matrix R{3, 3};  // orientation of the frame in frame 0
  GiNaC::matrix p{3, 1};  // origin in frame 0
};

struct Model {
  RobotDescription desc;
  std::string name;
  int n = 0;                                // degrees of freedom
  std::vector<GiNaC::realsymbol> q;         // joint variables (only prismatic ones appear polynomially)
  std::vector<GiNaC::realsymbol> qd, qdd;   // joint velocities, accelerations
  std::vector<GiNaC::realsymbol> sigma, sigmad;  // reference velocity sigma and its derivative
  std::vector<AngleVar> angles;
  std::vector<Frame> frames;                // frames[0] = base, frames[i] = frame of link i
  // axis_point[i], axis_dir[i]: joint i+1's axis (a point on it and its unit direction), frame 0.
  std::vector<GiNaC::matrix> axis_point, axis_dir;

  // Standard parameters theta: per link m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz (first moments
  // and inertia tensor elements about the reference point, frame-i axes), then I_m per rotor,
  // then friction coefficients f_v, f_c per joint that declares them.
  std::vector<std::string> theta_names;
  std::vector<GiNaC::realsymbol> theta;
  std::vector<int> rotor_index;  // per joint: index of its I_m in theta, or -1
  // Friction parameters after the rotors, per joint in joint order: f_v then f_c (or -1).
  std::vector<int> viscous_index, coulomb_index;
  std::vector<GiNaC::realsymbol> sgn;  // sign(qd_j), with sign(0) = 0
  int N() const { return static_cast<int>(theta.size()); }

  // Derivative with respect to q_j, through the angle variables (d s/dphi = c, d c/dphi = -s).
  GiNaC::ex dq(const GiNaC::ex& f, int j) const;
  // Canonical form: expanded, with every s_k^e (e >= 2) reduced by s_k^2 = 1 - c_k^2.
  GiNaC::ex canon(const GiNaC::ex& f) const;
  // The variables an expression may depend on, for monomial extraction.
  GiNaC::lst variables() const;
  bool is_constant(const GiNaC::ex& f) const;
};

Model build_model(const RobotDescription& desc);

// Exact sine and cosine of a constant angle. Multiples of pi/12 and the like come out exact from
// GiNaC (0, 1, sqrt(3)/2 ...). Any other angle (alpha = 0.3) would stay as the opaque constants
// sin(3/10), cos(3/10), whose squares GiNaC cannot see sum to 1 -- base-parameter dependencies
// would be missed. Such an angle is replaced by the exact rational point of the unit circle
// (2t/(1+t^2), (1-t^2)/(1+t^2)) with t = the double nearest tan(angle/2), taken exactly, which
// moves the angle by about one unit in the last place of a double.
void exact_sin_cos(const GiNaC::ex& angle, GiNaC::ex& s, GiNaC::ex& c);

// The reference point of link i's inertial parameters (1-based link index), in frame 0.
GiNaC::matrix reference_point(const Model& m, int link);

// Nominal standard parameters theta from the robot file's inertial data (exact). Links without
// data and rotors without inertia give zeros; `complete` tells whether everything was given.
std::vector<GiNaC::ex> nominal_standard_parameters(const Model& m, bool* complete);

}  // namespace dynreg::gen
