#pragma once
// The benchmark's stated noise and the torque RMS a perfect model leaves on the processed data.
//
// White noise of std s through the zero-phase filter keeps the variance
//   s^2 * (1/pi) * int_0^pi |H(e^{iw})|^4 dw,   |H|^2 = 1 / (1 + (tan(w/2) / tan(pi fc / fs))^{2N})
// (butterworth.hpp's closed-form magnitude; integrated here numerically, independently of the
// filter's code), and decimation does not change it.
#include "identification.hpp"

#include <Eigen/Dense>

#include <cmath>

// Torque noise of the benchmark, N m: joints 1-3 (large motors) 0.5, 0.5, 0.2; wrist 0.05. For
// arms with other DOF counts, 0.2 for every joint.
inline Eigen::VectorXd benchmark_noise(int dof) {
  if (dof == 6) return (Eigen::VectorXd(6) << 0.5, 0.5, 0.2, 0.05, 0.05, 0.05).finished();
  return Eigen::VectorXd::Constant(dof, 0.2);
}

inline double filtered_noise_floor(double sigma, const dynreg::ident::ProcessingSettings& p, double fs) {
  const int steps = 200000;
  const double tc = std::tan(M_PI * p.cutoff_hz / fs);
  double sum = 0;
  for (int i = 0; i < steps; ++i) {
    const double w = M_PI * (i + 0.5) / steps;
    const double h2 = 1 / (1 + std::pow(std::tan(w / 2) / tc, 2 * p.filter_order));
    sum += h2 * h2;
  }
  return sigma * std::sqrt(sum / steps);
}
