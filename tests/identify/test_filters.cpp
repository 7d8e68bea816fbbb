// Signal processing against closed forms: the Butterworth design's frequency response, the
// forward-backward filter's zero phase and |H|^2 gain on sinusoids, edge handling, central
// differences on polynomials, decimation.
#include "butterworth.hpp"
#include "differentiate.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>

using namespace dynreg::ident;

namespace {
// |H(e^{iw})|^2 of an order-N digital Butterworth with pre-warped cut-off fc (closed form).
double butterworth_gain2(int N, double f, double fc, double fs) {
  return 1 / (1 + std::pow(std::tan(M_PI * f / fs) / std::tan(M_PI * fc / fs), 2 * N));
}
std::complex<double> response(const Butterworth& bw, double f, double fs) {
  const std::complex<double> z1 = std::exp(std::complex<double>(0, -2 * M_PI * f / fs));
  std::complex<double> h = 1;
  for (const Biquad& q : bw.sections()) h *= (q.b0 + q.b1 * z1 + q.b2 * z1 * z1) / (1.0 + q.a1 * z1 + q.a2 * z1 * z1);
  return h;
}
}  // namespace

TEST_CASE("butterworth: the designed sections have the Butterworth magnitude response", "[identify]") {
  const double fs = 1000;
  for (int N = 1; N <= 6; ++N)
    for (double fc : {2.0, 5.0, 50.0, 200.0}) {
      const Butterworth bw(N, fc, fs);
      CHECK(std::norm(response(bw, fc, fs)) == Approx(0.5).epsilon(1e-9));  // -3 dB at fc
      for (double f : {0.0, 0.3 * fc, 0.9 * fc, 1.5 * fc, 4 * fc})
        if (f < fs / 2) CHECK(std::norm(response(bw, f, fs)) == Approx(butterworth_gain2(N, f, fc, fs)).margin(1e-12).epsilon(1e-9));
    }
}

TEST_CASE("butterworth: forward-backward has zero phase and gain |H|^2 on a sinusoid", "[identify]") {
  const double fs = 1000, fc = 5;
  const Butterworth bw(4, fc, fs);
  for (double f : {1.0, 4.0, 5.0, 7.0}) {
    const int S = 20000;
    Eigen::VectorXd x(S);
    for (int k = 0; k < S; ++k) x[k] = std::sin(2 * M_PI * f * k / fs);
    const Eigen::VectorXd y = bw.filtfilt(x);
    // Project the middle (away from the edges) on sin and cos: y = a sin + b cos.
    double a = 0, b = 0, ss = 0;
    for (int k = 5000; k < 15000; ++k) {
      const double s = std::sin(2 * M_PI * f * k / fs), c = std::cos(2 * M_PI * f * k / fs);
      a += y[k] * s, b += y[k] * c, ss += s * s;
    }
    CHECK(a / ss == Approx(butterworth_gain2(4, f, fc, fs)).epsilon(2e-3));
    CHECK(std::abs(b / ss) < 2e-3);  // no phase shift
  }
}

TEST_CASE("butterworth: constants and straight lines pass unchanged, edges included", "[identify]") {
  const Butterworth bw(4, 5, 1000);
  Eigen::VectorXd c = Eigen::VectorXd::Constant(3000, 2.5), line(3000);
  for (int k = 0; k < 3000; ++k) line[k] = -1 + 0.01 * k;
  CHECK((bw.filtfilt(c) - c).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((bw.filtfilt(line) - line).cwiseAbs().maxCoeff() < 1e-6 * 30);  // 30: the line's range
}

TEST_CASE("differentiate: central differences are exact on quadratics (qd) and cubics (qdd), ends too", "[identify]") {
  const double h = 0.01;
  Eigen::MatrixXd x(50, 2), d1(50, 2), d2(50, 2);
  for (int k = 0; k < 50; ++k) {
    const double t = k * h;
    x(k, 0) = 3 - 2 * t + 5 * t * t, d1(k, 0) = -2 + 10 * t;
    x(k, 1) = 1 + t - 4 * t * t + 2 * t * t * t, d2(k, 1) = -8 + 12 * t;
  }
  CHECK((first_derivative(x, h).col(0) - d1.col(0)).cwiseAbs().maxCoeff() < 1e-10);
  CHECK((second_derivative(x, h).col(1) - d2.col(1)).cwiseAbs().maxCoeff() < 1e-7);
}

TEST_CASE("differentiate: decimation keeps every D-th sample from the first", "[identify]") {
  Eigen::MatrixXd x(10, 1);
  for (int k = 0; k < 10; ++k) x(k, 0) = k;
  const Eigen::MatrixXd y = decimate_rows(x, 3);
  REQUIRE(y.rows() == 4);
  CHECK(y(0, 0) == 0);
  CHECK(y(3, 0) == 9);
}
