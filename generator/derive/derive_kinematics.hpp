#pragma once
// Stage 3, shared part: the forward kinematics in frame 0 (derive_kinematics.cpp), used by the
// kinematics programs and by the task-space programs (derive_task.cpp).
#include "derive_motion.hpp"

#include <vector>

namespace dynreg::gen {

struct Pose {
  M3 R;  // frame k in frame 0
  V3 o;  // o_k in frame 0
};

struct Axis {
  V3 z;         // unit direction, frame 0
  V3 point;     // a point of the axis, frame 0
  int carrier;  // the link it is fixed in (-1: the base); its angular velocity turns z
};

struct Chain {
  std::vector<Pose> pose;  // per link
  std::vector<Axis> axis;  // per joint
  V3 x;                    // origin of the last frame
};

// Forward composition of the joint transforms, one block per frame.
Chain compose(const Model& m, ProgramBuilder& P);

// Column j of the geometric Jacobian at the point x: linear rows z_j x (x - point) (revolute)
// or z_j (prismatic); angular rows z_j (revolute) or 0 (prismatic).
V3 jacobian_linear_column(const Model& m, const Chain& ch, int j, const V3& x);
V3 jacobian_angular_column(const Model& m, const Chain& ch, int j);

// d/dt of every column of the geometric Jacobian at x (linear and angular rows) for the joint
// velocities qd, from one forward pass of angular and origin velocities in frame 0.
struct JacobianDot {
  std::vector<V3> linear, angular;
};
JacobianDot jacobian_dot_columns(const Model& m, const Chain& ch, ProgramBuilder& P);

}  // namespace dynreg::gen
