#pragma once
// Fallbacks for the fused regressor products of the control step, eqs. (33) and (36):
//   tau = Y(q, qd, sigma, sigmad) pi        w = Y(q, qd, sigma, sigmad)^T v
// formed the plain way: Y (n x p, row-major) from the generated regressor, then multiplied.
// One instance per robot (the template arguments), so each is an ordinary function with the
// signature the generated <robot>_regressor_times / <robot>_regressor_transpose_times will have;
// RobotModel stores whichever exists. No heap: Y lives on the stack (n*p doubles).
namespace dynreg::fallback {

using RegressorFn = void (*)(const double*, const double*, const double*, const double*, double*);

template <RegressorFn regressor, int n, int p>
void regressor_times(const double* q, const double* qd, const double* sigma, const double* sigmad,
                     const double* pi, double* tau) {
  double Y[n * p];
  regressor(q, qd, sigma, sigmad, Y);
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int j = 0; j < p; ++j) s += Y[i * p + j] * pi[j];
    tau[i] = s;
  }
}

template <RegressorFn regressor, int n, int p>
void regressor_transpose_times(const double* q, const double* qd, const double* sigma, const double* sigmad,
                               const double* v, double* w) {
  double Y[n * p];
  regressor(q, qd, sigma, sigmad, Y);
  for (int j = 0; j < p; ++j) w[j] = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < p; ++j) w[j] += Y[i * p + j] * v[i];
}

}  // namespace dynreg::fallback
