#pragma once
// Gains of the force/position controller: λ1, λ2 of eq. (10), k_D of eq. (33), Γ of eq. (36),
// and the stiffness estimate k̂ used only to check the stability condition of eq. (32),
// λ1² > 2·λ2·k̂, which makes V of eq. (31) positive definite and V̇ ≤ 0.
#include <Eigen/Dense>

#include <stdexcept>
#include <string>

namespace dynreg::control {

struct ControlGains {
  double lambda1 = 200.0;  // λ1 [1/s], weight of the position error in eq. (10)
  double lambda2 = 0.15;   // λ2 [1/kg], weight of the force-error integral in eq. (10)
  double kD = 400.0;       // k_D [kg/s], damping of eq. (33) (printed "kp" in the scan)
  double k_hat = 1e5;      // k̂ [N/m], stiffness estimate of the plane (stability check only)
  bool adapt = false;      // false: known-parameter mode, θ̂ constant (cases (a), (b))
  Eigen::MatrixXd Gamma;   // Γ (p x p), Γ = Γᵀ > 0, used when adapt is true (eq. (36))
  bool allow_unstable = false;  // run even if λ1² ≤ 2·λ2·k̂ (explicitly requested)
};

class GainError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws GainError naming the violated condition: λ1, λ2, k_D, k̂ > 0 and finite; λ1² > 2·λ2·k̂
// unless allow_unstable; with adapt, Γ is p x p, symmetric and positive definite.
void validate(const ControlGains& gains, int num_params);

// The margin λ1² − 2·λ2·k̂ of the stability condition (positive when it holds).
inline double stability_margin(const ControlGains& g) { return g.lambda1 * g.lambda1 - 2.0 * g.lambda2 * g.k_hat; }

}  // namespace dynreg::control
