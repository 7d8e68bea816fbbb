#pragma once
// Zero-phase low-pass filtering: a digital Butterworth filter of order N designed by the bilinear
// transform, run forward and backward.
//
// Design: analog prototype poles s_k = W exp(i pi (2k + N - 1) / (2N)), k = 1..N, with the cut-off
// pre-warped, W = 2 fs tan(pi fc / fs), so that the digital -3 dB point is exactly fc; bilinear
// map z = (2 fs + s) / (2 fs - s); all N zeros at z = -1; gain set so that H(1) = 1. Realized as
// second-order sections (a first-order one for odd N), transposed direct form II. Its magnitude:
//
//   |H(e^{i w})|^2 = 1 / (1 + (tan(w/2) / tan(pi fc / fs))^{2N}),   w = 2 pi f / fs,
//
// and forward-backward filtering gives |H|^2 with zero phase. The ends are padded with the signal's
// odd reflection (6 cut-off periods long) and each section starts in the steady state of the first
// value, so a constant passes through unchanged at the edges too, and a straight line to within
// about 1e-6 of its lag.
#include <Eigen/Dense>

#include <vector>

namespace dynreg::ident {

struct Biquad {
  double b0, b1, b2, a1, a2;  // y = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2) x
};

class Butterworth {
 public:
  Butterworth(int order, double cutoff_hz, double sample_rate_hz);
  const std::vector<Biquad>& sections() const { return sections_; }
  // One pass, causal, starting from the steady state of x[0].
  Eigen::VectorXd filter(const Eigen::VectorXd& x) const;
  // Forward-backward with reflected padding: zero phase, magnitude |H|^2.
  Eigen::VectorXd filtfilt(const Eigen::VectorXd& x) const;
  // Every column of m.
  Eigen::MatrixXd filtfilt_columns(const Eigen::MatrixXd& m) const;
  int padding() const { return padding_; }

 private:
  std::vector<Biquad> sections_;
  int padding_;
};

}  // namespace dynreg::ident
