#include "differentiate.hpp"

#include <stdexcept>

namespace dynreg::ident {

Eigen::MatrixXd first_derivative(const Eigen::MatrixXd& x, double h) {
  const Eigen::Index S = x.rows();
  if (S < 3) throw std::invalid_argument("differentiation needs at least 3 samples");
  Eigen::MatrixXd d(S, x.cols());
  for (Eigen::Index k = 1; k + 1 < S; ++k) d.row(k) = (x.row(k + 1) - x.row(k - 1)) / (2 * h);
  d.row(0) = (-3 * x.row(0) + 4 * x.row(1) - x.row(2)) / (2 * h);
  d.row(S - 1) = (3 * x.row(S - 1) - 4 * x.row(S - 2) + x.row(S - 3)) / (2 * h);
  return d;
}

Eigen::MatrixXd second_derivative(const Eigen::MatrixXd& x, double h) {
  const Eigen::Index S = x.rows();
  if (S < 4) throw std::invalid_argument("second derivative needs at least 4 samples");
  Eigen::MatrixXd d(S, x.cols());
  for (Eigen::Index k = 1; k + 1 < S; ++k) d.row(k) = (x.row(k + 1) - 2 * x.row(k) + x.row(k - 1)) / (h * h);
  d.row(0) = (2 * x.row(0) - 5 * x.row(1) + 4 * x.row(2) - x.row(3)) / (h * h);
  d.row(S - 1) = (2 * x.row(S - 1) - 5 * x.row(S - 2) + 4 * x.row(S - 3) - x.row(S - 4)) / (h * h);
  return d;
}

Eigen::MatrixXd decimate_rows(const Eigen::MatrixXd& x, int factor) {
  if (factor < 1) throw std::invalid_argument("decimation factor must be >= 1");
  const Eigen::Index S = (x.rows() + factor - 1) / factor;
  Eigen::MatrixXd y(S, x.cols());
  for (Eigen::Index k = 0; k < S; ++k) y.row(k) = x.row(k * factor);
  return y;
}

}  // namespace dynreg::ident
