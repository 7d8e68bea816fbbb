#include "control/orientation_error.hpp"

#include <algorithm>
#include <cmath>

namespace dynreg::control {

// atan2 keeps small angles exact (acos(η) near η = 1 resolves only ~3e-8 rad).
double OrientationError::angle() const { return 2.0 * std::atan2(0.5 * e.norm(), eta); }

OrientationError orientation_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& R_desired) {
  Eigen::Quaterniond Q(R * R_desired.transpose());
  if (Q.w() < 0.0) Q.coeffs() = -Q.coeffs();
  OrientationError out;
  const Eigen::Vector3d eps = Q.vec();
  out.eta = Q.w();
  out.e = 2.0 * eps;
  Eigen::Matrix3d skew;
  skew << 0, -eps.z(), eps.y(), eps.z(), 0, -eps.x(), -eps.y(), eps.x(), 0;
  out.rate = out.eta * Eigen::Matrix3d::Identity() - skew;
  return out;
}

}  // namespace dynreg::control
