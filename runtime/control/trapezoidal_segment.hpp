#pragma once
// A straight task-space segment p0 → p1 with a trapezoidal velocity profile (constant
// acceleration, cruise, constant deceleration), including the triangular case in which the
// cruise phase vanishes. The case study of the paper (section 6) chains two of them.
#include <Eigen/Dense>

namespace dynreg::control {

struct DesiredMotion {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // x_d
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  // ẋ_d
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // ẍ_d
};

class TrapezoidalSegment {
 public:
  // Given duration T and maximum (cruise) velocity v_max, as the paper specifies its segments.
  // With L = |p1 − p0|: the acceleration time is t_a = T − L/v_max, a trapezoid when
  // L/T < v_max < 2L/T, triangular at v_max = 2L/T. A v_max above 2L/T is a bound that is not
  // reached: the profile is then triangular with peak 2L/T. v_max ≤ L/T cannot cover L in T:
  // std::invalid_argument.
  static TrapezoidalSegment from_duration(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double T,
                                          double v_max);
  // Minimum-time profile under |v| ≤ v_max, |a| ≤ a_max: triangular when L < v_max²/a_max.
  static TrapezoidalSegment from_limits(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double v_max,
                                        double a_max);

  // Motion at time τ from the start of the segment (τ < 0: at p0 at rest; τ > T: at p1 at rest).
  DesiredMotion at(double tau) const;
  // Path length s(τ) and its derivatives along the unit direction.
  double s(double tau) const;
  double sd(double tau) const;
  double sdd(double tau) const;

  const Eigen::Vector3d& start() const { return p0_; }
  const Eigen::Vector3d& end() const { return p1_; }
  double length() const { return L_; }
  double duration() const { return T_; }
  double accel_time() const { return ta_; }      // t_a (= T/2 when triangular)
  double peak_velocity() const { return v_; }    // cruise (or triangular peak) speed
  double acceleration() const { return acc_; }   // |s̈| in the ramps
  bool triangular() const { return T_ > 0 && ta_ >= 0.5 * T_ * (1.0 - 1e-12); }

 private:
  TrapezoidalSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double T, double ta, double v);
  Eigen::Vector3d p0_, p1_, u_;
  double L_ = 0, T_ = 0, ta_ = 0, v_ = 0, acc_ = 0;
};

}  // namespace dynreg::control
