#include "control/manipulator.hpp"

#include <fmt/format.h>

#include <array>
#include <stdexcept>
#include <vector>

namespace dynreg::control {

namespace {
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void require_size(const VectorXd& v, int n, const char* what) {
  if (v.size() != n) {
    throw std::invalid_argument(fmt::format("{}: size {} where {} is expected", what, v.size(), n));
  }
}
}  // namespace

Manipulator::Manipulator(const RobotModel& model) : model_(model) {
  if (model_.dof <= 0 || model_.num_base <= 0 || model_.num_std <= 0 || !model_.regressor ||
      !model_.base_parameters || !model_.mass_matrix || !model_.coriolis_matrix || !model_.gravity ||
      !model_.position || !model_.jacobian || !model_.jacobian_dot_times || !model_.geometric_jacobian ||
      !model_.nominal_standard_parameters || !model_.regressor_times || !model_.regressor_transpose_times ||
      !model_.forward_dynamics) {
    throw std::invalid_argument("Manipulator: incomplete RobotModel function table");
  }
}

MatrixXd Manipulator::regressor(const VectorXd& q, const VectorXd& qd, const VectorXd& sigma,
                                const VectorXd& sigmad) const {
  const int n = dof();
  require_size(q, n, "regressor q");
  require_size(qd, n, "regressor qd");
  require_size(sigma, n, "regressor sigma");
  require_size(sigmad, n, "regressor sigmad");
  RowMajor Y(n, num_base());
  model_.regressor(q.data(), qd.data(), sigma.data(), sigmad.data(), Y.data());
  return Y;
}

VectorXd Manipulator::regressor_times(const VectorXd& q, const VectorXd& qd, const VectorXd& sigma,
                                      const VectorXd& sigmad, const VectorXd& pi) const {
  VectorXd tau;
  regressor_times(q, qd, sigma, sigmad, pi, tau);
  return tau;
}

void Manipulator::regressor_times(const VectorXd& q, const VectorXd& qd, const VectorXd& sigma, const VectorXd& sigmad,
                                  const VectorXd& pi, VectorXd& tau) const {
  const int n = dof();
  require_size(q, n, "regressor_times q");
  require_size(qd, n, "regressor_times qd");
  require_size(sigma, n, "regressor_times sigma");
  require_size(sigmad, n, "regressor_times sigmad");
  require_size(pi, num_base(), "regressor_times pi");
  tau.resize(n);
  model_.regressor_times(q.data(), qd.data(), sigma.data(), sigmad.data(), pi.data(), tau.data());
}

VectorXd Manipulator::regressor_transpose_times(const VectorXd& q, const VectorXd& qd, const VectorXd& sigma,
                                                const VectorXd& sigmad, const VectorXd& v) const {
  VectorXd w;
  regressor_transpose_times(q, qd, sigma, sigmad, v, w);
  return w;
}

void Manipulator::regressor_transpose_times(const VectorXd& q, const VectorXd& qd, const VectorXd& sigma,
                                            const VectorXd& sigmad, const VectorXd& v, VectorXd& w) const {
  const int n = dof();
  require_size(q, n, "regressor_transpose_times q");
  require_size(qd, n, "regressor_transpose_times qd");
  require_size(sigma, n, "regressor_transpose_times sigma");
  require_size(sigmad, n, "regressor_transpose_times sigmad");
  require_size(v, n, "regressor_transpose_times v");
  w.resize(num_base());
  model_.regressor_transpose_times(q.data(), qd.data(), sigma.data(), sigmad.data(), v.data(), w.data());
}

VectorXd Manipulator::base_parameters(const VectorXd& theta) const {
  require_size(theta, num_std(), "base_parameters theta");
  VectorXd pi(num_base());
  model_.base_parameters(theta.data(), pi.data());
  return pi;
}

VectorXd Manipulator::nominal_standard_parameters() const {
  VectorXd theta(num_std());
  model_.nominal_standard_parameters(theta.data());
  return theta;
}

MatrixXd Manipulator::mass_matrix(const VectorXd& q, const VectorXd& pi) const {
  require_size(q, dof(), "mass_matrix q");
  require_size(pi, num_base(), "mass_matrix pi");
  RowMajor B(dof(), dof());
  model_.mass_matrix(q.data(), pi.data(), B.data());
  return B;
}

MatrixXd Manipulator::coriolis_matrix(const VectorXd& q, const VectorXd& qd, const VectorXd& pi) const {
  require_size(q, dof(), "coriolis_matrix q");
  require_size(qd, dof(), "coriolis_matrix qd");
  require_size(pi, num_base(), "coriolis_matrix pi");
  RowMajor C(dof(), dof());
  model_.coriolis_matrix(q.data(), qd.data(), pi.data(), C.data());
  return C;
}

bool Manipulator::forward_dynamics(const VectorXd& q, const VectorXd& qd, const VectorXd& tau, const VectorXd& pi,
                                   VectorXd& qdd) const {
  require_size(q, dof(), "forward_dynamics q");
  require_size(qd, dof(), "forward_dynamics qd");
  require_size(tau, dof(), "forward_dynamics tau");
  require_size(pi, num_base(), "forward_dynamics pi");
  VectorXd out(dof());  // qdd is written only on success
  if (model_.forward_dynamics(q.data(), qd.data(), tau.data(), pi.data(), out.data()) != 0) return false;
  qdd.swap(out);
  return true;
}

VectorXd Manipulator::gravity(const VectorXd& q, const VectorXd& pi) const {
  require_size(q, dof(), "gravity q");
  require_size(pi, num_base(), "gravity pi");
  VectorXd g(dof());
  model_.gravity(q.data(), pi.data(), g.data());
  return g;
}

Vector3d Manipulator::position(const VectorXd& q) const {
  require_size(q, dof(), "position q");
  Vector3d x;
  model_.position(q.data(), x.data());
  return x;
}

MatrixXd Manipulator::jacobian(const VectorXd& q) const {
  MatrixXd J;
  jacobian(q, J);
  return J;
}

namespace {
// A generated row-major rows x n matrix into the column-major J, through a buffer on the stack
// for up to kStackJoints joints (no allocation, no shared state: any thread, any arm), on the heap
// beyond.
constexpr int kStackJoints = 32;
template <class Generated>
void row_major_into(MatrixXd& J, int rows, int n, Generated generated) {
  std::array<double, 6 * kStackJoints> stack;
  std::vector<double> heap(n > kStackJoints ? static_cast<size_t>(rows * n) : 0);
  double* buffer = n > kStackJoints ? heap.data() : stack.data();
  generated(buffer);
  J.resize(rows, n);
  J = Eigen::Map<const RowMajor>(buffer, rows, n);
}
}  // namespace

void Manipulator::jacobian(const VectorXd& q, MatrixXd& J) const {
  require_size(q, dof(), "jacobian q");
  row_major_into(J, 3, dof(), [&](double* out) { model_.jacobian(q.data(), out); });
}

void Manipulator::geometric_jacobian(const VectorXd& q, MatrixXd& J) const {
  require_size(q, dof(), "geometric_jacobian q");
  row_major_into(J, 6, dof(), [&](double* out) { model_.geometric_jacobian(q.data(), out); });
}

Vector3d Manipulator::jacobian_dot_times(const VectorXd& q, const VectorXd& qd, const VectorXd& v) const {
  require_size(q, dof(), "jacobian_dot_times q");
  require_size(qd, dof(), "jacobian_dot_times qd");
  require_size(v, dof(), "jacobian_dot_times v");
  Vector3d Jdv;
  model_.jacobian_dot_times(q.data(), qd.data(), v.data(), Jdv.data());
  return Jdv;
}

MatrixXd Manipulator::jacobian_dot(const VectorXd& q, const VectorXd& qd) const {
  MatrixXd Jd(3, dof());
  for (int j = 0; j < dof(); ++j) Jd.col(j) = jacobian_dot_times(q, qd, VectorXd::Unit(dof(), j));
  return Jd;
}

MatrixXd Manipulator::geometric_jacobian(const VectorXd& q) const {
  MatrixXd J;
  geometric_jacobian(q, J);
  return J;
}

double Manipulator::kinetic_energy(const VectorXd& q, const VectorXd& qd, const VectorXd& pi) const {
  return 0.5 * qd.dot(mass_matrix(q, pi) * qd);
}

double Manipulator::potential_energy(const VectorXd& q, const VectorXd& pi, const VectorXd& q_ref) const {
  // 8-point Gauss–Legendre on [0, 1], composite over `panels` sub-intervals.
  static const double node[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                 0.9602898564975363};
  static const double weight[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                   0.1012285362903763};
  const VectorXd dq = q - q_ref;
  const int panels = 8;
  double U = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double a = double(p) / panels, h = 1.0 / panels, mid = a + 0.5 * h;
    for (int i = 0; i < 4; ++i) {
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        const double s = mid + sgn * 0.5 * h * node[i];
        U += 0.5 * h * weight[i] * gravity(q_ref + s * dq, pi).dot(dq);
      }
    }
  }
  return U;
}

VectorXd Manipulator::inverse_kinematics(const Vector3d& x, const VectorXd& q_guess, double tol) const {
  require_size(q_guess, dof(), "inverse_kinematics q_guess");
  if (dof() < 3) throw std::invalid_argument("inverse_kinematics: needs at least 3 joints to place x");
  VectorXd q = q_guess;
  for (int it = 0; it < 100; ++it) {
    const Vector3d err = x - position(q);
    if (err.norm() < tol) return q;
    const MatrixXd J = jacobian(q);
    // Damped least squares keeps the step bounded near a singularity.
    const double mu = 1e-6;
    const Eigen::Matrix3d A = J * J.transpose() + mu * mu * Eigen::Matrix3d::Identity();
    VectorXd step = J.transpose() * A.ldlt().solve(err);
    const double max_step = 0.2;
    if (step.norm() > max_step) step *= max_step / step.norm();
    q += step;
  }
  throw std::runtime_error(fmt::format("inverse_kinematics: no convergence to x = ({}, {}, {})", x.x(),
                                       x.y(), x.z()));
}

}  // namespace dynreg::control
