#pragma once
// Derivatives of regularly sampled signals (step h) by central differences, second order at every
// sample, and decimation:
//
//   x'_k  = (x_{k+1} - x_{k-1}) / (2h),            ends: (-3x_0 + 4x_1 - x_2) / (2h), mirrored
//   x''_k = (x_{k+1} - 2x_k + x_{k-1}) / h^2,       ends: (2x_0 - 5x_1 + 4x_2 - x_3) / h^2, mirrored
//   decimate(x, D)_k = x_{kD}  (low-pass first: decimation does not filter)
//
// Exact for polynomials of degree 2 (x') and 3 (x''). Columns are signals.
#include <Eigen/Dense>

namespace dynreg::ident {

Eigen::MatrixXd first_derivative(const Eigen::MatrixXd& x, double h);
Eigen::MatrixXd second_derivative(const Eigen::MatrixXd& x, double h);
Eigen::MatrixXd decimate_rows(const Eigen::MatrixXd& x, int factor);

}  // namespace dynreg::ident
