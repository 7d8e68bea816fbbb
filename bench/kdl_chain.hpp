#pragma once
// Orocos KDL's view of a robot: a KDL::Chain built from the DH numbers and the standard
// parameters theta, for ChainIdSolver_RNE (the well-known numeric library's inverse dynamics).
// KDL has no rotor model (its scalar joint inertia is not the gyroscopic rotor of the paper), so
// only chains without rotors are accepted.
#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>

#include <stdexcept>

#include "numeric_rnea.hpp"

namespace dynreg::bench {

// Standard DH: segment i = joint about z_{i-1} (RotZ/TransZ at the segment root) followed by
// Frame::DH(a, alpha, d, theta) = Rz(theta) Tz(d) Tx(a) Rx(alpha). KDL expresses a segment's
// inertia in its tip frame (frame i) about the tip origin, i.e. dynreg's own_frame reference.
inline KDL::Chain kdl_chain(const NumericRobot& r, const double* theta) {
  if (r.previous_frame) throw std::invalid_argument("kdl_chain: needs the own_frame inertial reference");
  if (r.num_rotors() != 0) throw std::invalid_argument("kdl_chain: KDL has no rotor model");
  KDL::Chain chain;
  for (int i = 0; i < r.n; ++i) {
    const NumericJoint& j = r.joints[i];
    const double* th = theta + 10 * i;
    const double m = th[0];
    const double cx = m > 0 ? th[1] / m : 0.0, cy = m > 0 ? th[2] / m : 0.0, cz = m > 0 ? th[3] / m : 0.0;
    // Parallel-axis theorem back to the centre of mass (tensor elements, Ixy = -int xy dm).
    const KDL::RotationalInertia Ic(th[4] - m * (cy * cy + cz * cz), th[7] - m * (cx * cx + cz * cz),
                                    th[9] - m * (cx * cx + cy * cy), th[5] + m * cx * cy, th[6] + m * cx * cz,
                                    th[8] + m * cy * cz);
    chain.addSegment(KDL::Segment(KDL::Joint(j.prismatic ? KDL::Joint::TransZ : KDL::Joint::RotZ),
                                  KDL::Frame::DH(j.a, j.alpha, j.d, j.theta),
                                  KDL::RigidBodyInertia(m, KDL::Vector(cx, cy, cz), Ic)));
  }
  return chain;
}

}  // namespace dynreg::bench
