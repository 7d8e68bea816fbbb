#include "control/trapezoidal_segment.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace dynreg::control {

TrapezoidalSegment::TrapezoidalSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double T,
                                       double ta, double v)
    : p0_(p0), p1_(p1), L_((p1 - p0).norm()), T_(T), ta_(ta), v_(v) {
  u_ = L_ > 0 ? Eigen::Vector3d((p1 - p0) / L_) : Eigen::Vector3d::Zero();
  acc_ = ta_ > 0 ? v_ / ta_ : 0.0;
}

TrapezoidalSegment TrapezoidalSegment::from_duration(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                                     double T, double v_max) {
  if (!p0.allFinite() || !p1.allFinite()) throw std::invalid_argument("segment: non-finite end point");
  const double L = (p1 - p0).norm();
  if (!(T > 0.0) || !std::isfinite(T)) throw std::invalid_argument(fmt::format("segment: duration {} must be positive", T));
  if (L == 0.0) return TrapezoidalSegment(p0, p1, T, 0.5 * T, 0.0);
  if (!(v_max > L / T)) {
    throw std::invalid_argument(fmt::format(
        "segment: v_max = {} m/s cannot cover {} m in {} s (needs v_max > L/T = {})", v_max, L, T, L / T));
  }
  // t_a = T − L/v; the triangular limit is t_a = T/2 (v = 2L/T). Round-off near it is accepted.
  const double v_tri = 2.0 * L / T;
  if (v_max >= v_tri * (1.0 - 1e-12)) return TrapezoidalSegment(p0, p1, T, 0.5 * T, v_tri);
  return TrapezoidalSegment(p0, p1, T, T - L / v_max, v_max);
}

TrapezoidalSegment TrapezoidalSegment::from_limits(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                                   double v_max, double a_max) {
  if (!(v_max > 0.0) || !(a_max > 0.0)) throw std::invalid_argument("segment: v_max and a_max must be positive");
  const double L = (p1 - p0).norm();
  if (L == 0.0) return TrapezoidalSegment(p0, p1, 0.0, 0.0, 0.0);
  if (L >= v_max * v_max / a_max) {  // trapezoid: cruise at v_max
    const double ta = v_max / a_max;
    return TrapezoidalSegment(p0, p1, L / v_max + ta, ta, v_max);
  }
  const double ta = std::sqrt(L / a_max);  // triangular: peak sqrt(L a_max) < v_max
  return TrapezoidalSegment(p0, p1, 2.0 * ta, ta, a_max * ta);
}

double TrapezoidalSegment::s(double t) const {
  if (t <= 0.0 || L_ == 0.0) return 0.0;
  if (t >= T_) return L_;
  if (t < ta_) return 0.5 * acc_ * t * t;
  if (t <= T_ - ta_) return 0.5 * acc_ * ta_ * ta_ + v_ * (t - ta_);
  const double r = T_ - t;
  return L_ - 0.5 * acc_ * r * r;
}

double TrapezoidalSegment::sd(double t) const {
  if (t <= 0.0 || t >= T_ || L_ == 0.0) return 0.0;
  if (t < ta_) return acc_ * t;
  if (t <= T_ - ta_) return v_;
  return acc_ * (T_ - t);
}

double TrapezoidalSegment::sdd(double t) const {
  if (t <= 0.0 || t >= T_ || L_ == 0.0) return 0.0;
  if (t < ta_) return acc_;
  if (t <= T_ - ta_) return 0.0;
  return -acc_;
}

DesiredMotion TrapezoidalSegment::at(double t) const {
  DesiredMotion m;
  m.x = p0_ + s(t) * u_;
  m.v = sd(t) * u_;
  m.a = sdd(t) * u_;
  return m;
}

}  // namespace dynreg::control
