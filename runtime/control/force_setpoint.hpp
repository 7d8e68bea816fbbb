#pragma once
// Force set point of the case study (section 6): f_d = 0 until a non-null contact force is first
// sensed, then the commanded value, kept from then on (also if contact is later lost).
#include <Eigen/Dense>

#include <optional>

namespace dynreg::control {

class ForceSetpoint {
 public:
  // threshold: a reading with ‖f‖ > threshold counts as a sensed contact force ("non-null").
  ForceSetpoint(const Eigen::Vector3d& commanded, double threshold)
      : commanded_(commanded), threshold_(threshold) {}

  // Call once per control period with the measured force; returns f_d for this period.
  Eigen::Vector3d update(double t, const Eigen::Vector3d& f_measured) {
    if (!switch_time_ && f_measured.norm() > threshold_) switch_time_ = t;
    return value();
  }
  Eigen::Vector3d value() const { return switch_time_ ? commanded_ : Eigen::Vector3d::Zero(); }
  std::optional<double> switch_time() const { return switch_time_; }
  const Eigen::Vector3d& commanded() const { return commanded_; }
  double threshold() const { return threshold_; }

 private:
  Eigen::Vector3d commanded_;
  double threshold_;
  std::optional<double> switch_time_;
};

}  // namespace dynreg::control
