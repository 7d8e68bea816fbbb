#pragma once
// Gains of the force/position controller: λ1, λ2 of eq. (10), k_D of eq. (33), Γ of eq. (36),
// and the stiffness estimate k̂ used only to check the stability condition of eq. (32),
// λ1² > 2·λ2·k̂, which makes V of eq. (31) positive definite and V̇ ≤ 0.
// For the 6-dimensional task k_D,o damps the orientation rows: eq. (33) becomes
// τ = Yπ̂ − Jᵀ diag(k_D·I₃, k_D,o·I₃) J (q̇ − σ) + J_vᵀ f (the two blocks have different units).
// No member has a default value: the case-study configuration (runtime/casestudy/case_config.hpp)
// is the one place where defaults live; an unset gain is NaN and fails validate().
#include <Eigen/Dense>

#include <limits>
#include <stdexcept>
#include <string>

namespace dynreg::control {

inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

enum class Adaptation {
  Off,  // known-parameter mode: π̂ constant (cases (a), (b))
  On,   // the adaptive law (36) with Γ (case (c))
};

struct ControlGains {
  double lambda1 = kUnset;         // λ1 [1/s], weight of the position error in eq. (10)
  double lambda2 = kUnset;         // λ2 [1/kg], weight of the force-error integral in eq. (10)
  double kD = kUnset;              // k_D [kg/s], damping of eq. (33) (printed "kp" in the scan)
  double kD_orientation = kUnset;  // k_D,o [N·m·s/rad], damping of the orientation rows (m = 6)
  double k_hat = kUnset;           // k̂ [N/m], stiffness estimate of the plane (stability check only)
  Adaptation adaptation = Adaptation::Off;
  Eigen::MatrixXd Gamma;           // Γ (p x p), Γ = Γᵀ > 0, used with Adaptation::On (eq. (36))
  bool allow_unstable = false;     // run even if λ1² ≤ 2·λ2·k̂ (explicitly requested)
  bool adapt() const { return adaptation == Adaptation::On; }
};

class GainError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws GainError naming the violated condition: λ1, λ2, k_D, k̂ > 0 and finite; λ1² > 2·λ2·k̂
// unless allow_unstable; with adaptation, Γ is p x p, symmetric and positive definite.
void validate(const ControlGains& gains, int num_params);

// The margin λ1² − 2·λ2·k̂ of the stability condition (positive when it holds).
inline double stability_margin(const ControlGains& g) { return g.lambda1 * g.lambda1 - 2.0 * g.lambda2 * g.k_hat; }

}  // namespace dynreg::control
