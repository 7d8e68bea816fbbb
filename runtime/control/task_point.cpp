#include "control/task_point.hpp"
#include "standard_parameters.hpp"
#include "eigen_decompositions.hpp"  // the decompositions, compiled once

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace dynreg::control {

namespace {
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
}

TaskPoint identify_task_point(const Manipulator& arm) {
  const int n = arm.dof(), N = arm.num_std();
  const int first = theta_layout::link_offset(n - 1);  // m_n, mx_n, ..., Izz_n
  const int samples = 6, rows_per = n * (n + 1);
  MatrixXd A(samples * rows_per, 12);  // unknowns: c (3), I (6), g0 (3)
  VectorXd b(samples * rows_per);
  const VectorXd zero = VectorXd::Zero(n);
  RowMajor Ystd(n, N);
  for (int k = 0; k < samples; ++k) {
    // Fixed, well spread configurations (no randomness: the same answer on every run).
    VectorXd q(n);
    for (int i = 0; i < n; ++i) q(i) = 0.3 + 0.7 * std::sin(1.3 * (k + 1) * (i + 1) + 0.4 * k);
    const MatrixXd Jv = arm.jacobian(q);
    for (int j = 0; j <= n; ++j) {
      const VectorXd acc = j == 0 ? zero : VectorXd(VectorXd::Unit(n, j - 1));
      arm.model().regressor_std(q.data(), zero.data(), zero.data(), acc.data(), Ystd.data());
      const int r = k * rows_per + j * n;
      A.block(r, 0, n, 9) = Ystd.block(0, first + 1, n, 9);
      A.block(r, 9, n, 3) = Jv.transpose();
      b.segment(r, n) = Jv.transpose() * (Jv * acc) - Ystd.col(first);
    }
  }
  const Eigen::JacobiSVD<MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const VectorXd& s = svd.singularValues();
  const double tol = 1e-10 * s(0);
  int rank = 0;
  while (rank < s.size() && s(rank) > tol) ++rank;
  // c and g0 (rows 0-2, 9-11 of the unknowns) must have no component in the null space.
  // Full rank leaves no null space: a 12 x 0 block, whose rows are not taken (Eigen would offset
  // its null data pointer, undefined behaviour that clang's UBSan reports).
  const MatrixXd null = svd.matrixV().rightCols(12 - rank);
  const double free_part = rank == 12 ? 0.0 : std::max(null.topRows(3).norm(), null.bottomRows(3).norm());
  if (free_part > 1e-8) {
    throw std::runtime_error(fmt::format("{}: the gravity vector and the task point cannot be identified from the "
                                         "generated regressor (rank {} of 12)",
                                         arm.name(), rank));
  }
  VectorXd sol = VectorXd::Zero(12);
  for (int i = 0; i < rank; ++i) sol += svd.matrixV().col(i) * (svd.matrixU().col(i).dot(b) / s(i));
  const double residual = (A * sol - b).norm(), scale = 1.0 + b.norm();
  if (!(residual <= 1e-9 * scale)) {
    throw std::runtime_error(fmt::format("{}: the generated dynamics are not those of a point mass at the task point "
                                         "(residual {:.3g})",
                                         arm.name(), residual));
  }
  return {sol.tail<3>(), sol.head<3>()};
}

}  // namespace dynreg::control
