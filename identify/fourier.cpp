#include "fourier.hpp"

#include <cmath>
#include <stdexcept>

namespace dynreg::ident {

FourierTrajectory::FourierTrajectory(int dof, int harmonics, double base_frequency)
    : f_(base_frequency), q0_(Eigen::VectorXd::Zero(dof)), a_(Eigen::MatrixXd::Zero(dof, harmonics)),
      b_(Eigen::MatrixXd::Zero(dof, harmonics)) {
  // One harmonic cannot start at rest and move: a_1 = b_1 = 0 would be forced.
  if (harmonics < 2) throw std::invalid_argument("a Fourier excitation needs at least 2 harmonics");
  if (!(base_frequency > 0)) throw std::invalid_argument("the base frequency must be positive");
}

void FourierTrajectory::set_free_parameters(const Eigen::VectorXd& x) {
  const int K = harmonics(), m = free_parameters_per_joint(K);
  if (x.size() != dof() * m) throw std::invalid_argument("wrong number of Fourier parameters");
  for (int j = 0; j < dof(); ++j) {
    const double* xj = x.data() + j * m;
    q0_[j] = xj[0];
    double sa = 0, sb = 0;
    for (int k = 2; k <= K; ++k) {
      a_(j, k - 1) = xj[k - 1];
      b_(j, k - 1) = xj[K - 1 + k - 1];
      sa += a_(j, k - 1);
      sb += k * b_(j, k - 1);
    }
    a_(j, 0) = -sa;
    b_(j, 0) = -sb;
  }
}

Eigen::VectorXd FourierTrajectory::free_parameters() const {
  const int K = harmonics(), m = free_parameters_per_joint(K);
  Eigen::VectorXd x(dof() * m);
  for (int j = 0; j < dof(); ++j) {
    x[j * m] = q0_[j];
    for (int k = 2; k <= K; ++k) {
      x[j * m + k - 1] = a_(j, k - 1);
      x[j * m + K - 1 + k - 1] = b_(j, k - 1);
    }
  }
  return x;
}

void FourierTrajectory::scale_motion(double s) {
  a_ *= s;
  b_ *= s;
}

JointSample FourierTrajectory::at(double t) const {
  const int n = dof(), K = harmonics();
  const double w = 2 * M_PI * f_;
  JointSample s{q0_, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  for (int k = 1; k <= K; ++k) {
    const double kw = k * w, sn = std::sin(kw * t), cs = std::cos(kw * t);
    for (int j = 0; j < n; ++j) {
      const double a = a_(j, k - 1), b = b_(j, k - 1);
      s.q[j] += (a * sn - b * cs) / kw;
      s.qd[j] += a * cs + b * sn;
      s.qdd[j] += kw * (-a * sn + b * cs);
    }
  }
  return s;
}

}  // namespace dynreg::ident
