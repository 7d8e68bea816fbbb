#pragma once
// The environment of the paper: a frictionless, elastically compliant plane, eqs. (13)–(14):
// f = K (x − x0), K = k n nᵀ, while the contact point is inside the plane (nᵀ(x − x0) > 0);
// f = 0 otherwise (the plane pushes, never pulls). f is the force the manipulator exerts on the
// environment, so the arm feels −f (eq. (1): B ẍ + ... = u − f).
#include <Eigen/Dense>

#include <limits>
#include <stdexcept>

namespace dynreg::control {

// No defaults here (runtime/casestudy/case_config.hpp holds the case study's); unset is NaN.
struct CompliantPlane {
  Eigen::Vector3d n = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());   // unit normal, into the environment
  Eigen::Vector3d x0 = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  // a point of the plane at rest [m]
  double k = std::numeric_limits<double>::quiet_NaN();  // stiffness coefficient [N/m]

  // Throws std::invalid_argument unless n is a unit vector and k > 0.
  void validate() const {
    if (!n.allFinite() || std::abs(n.norm() - 1.0) > 1e-12) throw std::invalid_argument("plane: n must be a unit vector");
    if (!(k > 0.0)) throw std::invalid_argument("plane: stiffness k must be positive");
    if (!x0.allFinite()) throw std::invalid_argument("plane: x0 must be finite");
  }
  double penetration(const Eigen::Vector3d& x) const { return n.dot(x - x0); }  // nᵀ(x − x0)
  bool in_contact(const Eigen::Vector3d& x) const { return penetration(x) > 0.0; }
  Eigen::Vector3d force(const Eigen::Vector3d& x) const {  // eqs. (13)–(14)
    const double d = penetration(x);
    return d > 0.0 ? Eigen::Vector3d(k * d * n) : Eigen::Vector3d::Zero();
  }
  double elastic_energy(const Eigen::Vector3d& x) const {  // ½ k d², d > 0
    const double d = penetration(x);
    return d > 0.0 ? 0.5 * k * d * d : 0.0;
  }
};

}  // namespace dynreg::control
