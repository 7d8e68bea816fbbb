#include "control/gains.hpp"
#include "eigen_decompositions.hpp"  // the decompositions, compiled once

#include <fmt/format.h>

#include <cmath>

namespace dynreg::control {

void validate(const ControlGains& g, int p) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw GainError(fmt::format("gain {} = {} must be positive and finite", name, v));
  };
  positive(g.lambda1, "lambda1");
  positive(g.lambda2, "lambda2");
  positive(g.kD, "kD");
  positive(g.k_hat, "stiffness estimate k_hat");
  if (stability_margin(g) <= 0.0 && !g.allow_unstable) {
    throw GainError(fmt::format(
        "gains violate the stability condition lambda1^2 > 2*lambda2*k_hat of eq. (32): lambda1^2 = {:g}, "
        "2*lambda2*k_hat = {:g} (lambda1 = {:g}, lambda2 = {:g}, k_hat = {:g}); V of eq. (31) is then not a "
        "Lyapunov function. Set allow_unstable_gains to run anyway.",
        g.lambda1 * g.lambda1, 2.0 * g.lambda2 * g.k_hat, g.lambda1, g.lambda2, g.k_hat));
  }
  if (!g.adapt()) return;
  if (g.Gamma.rows() != p || g.Gamma.cols() != p) {
    throw GainError(fmt::format("Gamma is {}x{}, the adaptive law (36) needs {}x{}", g.Gamma.rows(), g.Gamma.cols(), p, p));
  }
  if (!g.Gamma.allFinite() || (g.Gamma - g.Gamma.transpose()).cwiseAbs().maxCoeff() > 1e-12 * g.Gamma.cwiseAbs().maxCoeff()) {
    throw GainError("Gamma must be symmetric and finite (eq. (36))");
  }
  const double min_eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(g.Gamma).eigenvalues().minCoeff();
  if (!(min_eig > 0.0)) throw GainError(fmt::format("Gamma must be positive definite (smallest eigenvalue {:g})", min_eig));
}

}  // namespace dynreg::control
