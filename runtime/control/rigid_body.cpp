#include "control/rigid_body.hpp"
#include "standard_parameters.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace dynreg::control {

StandardParameters rigid_body_parameters(double mass, const Eigen::Vector3d& com,
                                         const Eigen::Matrix3d& Ic) {
  if (!(mass > 0.0) || !std::isfinite(mass)) {
    throw std::invalid_argument(fmt::format("rigid body: mass {} is not positive", mass));
  }
  if (!com.allFinite() || !Ic.allFinite()) throw std::invalid_argument("rigid body: non-finite data");
  if ((Ic - Ic.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + Ic.cwiseAbs().maxCoeff())) {
    throw std::invalid_argument("rigid body: inertia about the centre of mass is not symmetric");
  }
  const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Ic).eigenvalues();
  const double tol = 1e-12 * (1.0 + principal.cwiseAbs().maxCoeff());
  if (principal.minCoeff() < -tol || principal(0) + principal(1) < principal(2) - tol) {
    throw std::invalid_argument(fmt::format(
        "rigid body: inertia about the centre of mass violates positivity or the triangle inequality "
        "(principal moments {}, {}, {})",
        principal(0), principal(1), principal(2)));
  }
  const Eigen::Matrix3d I = Ic + mass * (com.squaredNorm() * Eigen::Matrix3d::Identity() - com * com.transpose());
  StandardParameters p;
  p << mass, mass * com.x(), mass * com.y(), mass * com.z(), I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2),
      I(2, 2);
  return p;
}

Eigen::Matrix3d diagonal_inertia(double Ixx, double Iyy, double Izz) {
  return Eigen::Vector3d(Ixx, Iyy, Izz).asDiagonal();
}

Eigen::VectorXd add_to_link(const Eigen::VectorXd& theta, int link, const StandardParameters& body) {
  if (link < 1 || theta_layout::link_offset(link) > theta.size()) {
    throw std::invalid_argument(fmt::format("add_to_link: link {} outside a θ of size {}", link, theta.size()));
  }
  Eigen::VectorXd out = theta;
  out.segment<theta_layout::per_link>(theta_layout::link_offset(link - 1)) += body;
  return out;
}

}  // namespace dynreg::control
