#include "butterworth.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>

namespace dynreg::ident {

Butterworth::Butterworth(int order, double fc, double fs) {
  if (order < 1 || order > 12) throw std::invalid_argument("Butterworth order must be 1..12");
  if (!(fc > 0 && fc < 0.5 * fs)) throw std::invalid_argument("Butterworth cut-off must be in (0, fs/2)");
  const double W = 2 * fs * std::tan(M_PI * fc / fs);
  auto bilinear = [fs](std::complex<double> s) { return (2 * fs + s) / (2 * fs - s); };
  // Poles in conjugate pairs: k and N + 1 - k; the real pole (k = (N + 1) / 2) for odd N.
  for (int k = 1; k <= order / 2; ++k) {
    std::complex<double> s = W * std::exp(std::complex<double>(0, M_PI * (2 * k + order - 1) / (2.0 * order)));
    std::complex<double> z = bilinear(s);
    Biquad q{1, 2, 1, -2 * z.real(), std::norm(z)};
    const double g = (1 + q.a1 + q.a2) / 4;  // H(1) = 1
    q.b0 *= g, q.b1 *= g, q.b2 *= g;
    sections_.push_back(q);
  }
  if (order % 2 == 1) {
    const double z = bilinear(std::complex<double>(-W, 0)).real();
    const double g = (1 - z) / 2;
    sections_.push_back({g, g, 0, -z, 0});
  }
  // The start transient (a ramp's lag) decays by about exp(-2.4 fc t): after 6 cut-off periods
  // it is below 1e-6 of the lag.
  padding_ = static_cast<int>(std::ceil(6 * fs / fc));
}

Eigen::VectorXd Butterworth::filter(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y = x;
  if (x.size() == 0) return y;
  for (const Biquad& q : sections_) {
    // Steady state for a constant input u = y[0] (transposed direct form II, unit DC gain).
    const double u = y[0];
    double s2 = q.b2 * u - q.a2 * u;
    double s1 = q.b1 * u - q.a1 * u + s2;
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      const double in = y[i], out = q.b0 * in + s1;
      s1 = q.b1 * in - q.a1 * out + s2;
      s2 = q.b2 * in - q.a2 * out;
      y[i] = out;
    }
  }
  return y;
}

Eigen::VectorXd Butterworth::filtfilt(const Eigen::VectorXd& x) const {
  const Eigen::Index S = x.size();
  if (S < 2) return x;
  const Eigen::Index L = std::min<Eigen::Index>(padding_, S - 1);
  Eigen::VectorXd ext(S + 2 * L);
  for (Eigen::Index i = 0; i < L; ++i) {
    ext[i] = 2 * x[0] - x[L - i];
    ext[S + L + i] = 2 * x[S - 1] - x[S - 2 - i];
  }
  ext.segment(L, S) = x;
  Eigen::VectorXd f = filter(ext);
  Eigen::VectorXd r = filter(f.reverse().eval()).reverse();
  return r.segment(L, S);
}

Eigen::MatrixXd Butterworth::filtfilt_columns(const Eigen::MatrixXd& m) const {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (Eigen::Index c = 0; c < m.cols(); ++c) out.col(c) = filtfilt(m.col(c));
  return out;
}

}  // namespace dynreg::ident
