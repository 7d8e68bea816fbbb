// Prints tau = Y(q, qd, qdd) pi of the 2-link planar arm generated from planar2.yaml, with the
// nominal parameters of that file, for one state; and the sizes of an installed dynreg robot.
#include <cstdio>

#include <planar2/planar2.h>   // generated at build time by dynreg_generate()
#include <puma560/puma560.h>   // installed with dynreg (dynreg::puma560)

static void print(const char* what, const double* v, int n) {
  std::printf("%s =", what);
  for (int i = 0; i < n; ++i) std::printf(" %.17g", v[i]);
  std::printf("\n");
}

int main() {
  const double q[planar2_DOF] = {0.3, -0.7};
  const double qd[planar2_DOF] = {0.5, -1.2};
  const double qdd[planar2_DOF] = {1.1, 0.4};

  double theta[planar2_NUM_STD_PARAMS], pi[planar2_NUM_BASE_PARAMS];
  planar2_nominal_standard_parameters(theta);
  planar2_base_parameters(theta, pi);

  double Y[planar2_DOF * planar2_NUM_BASE_PARAMS];
  planar2_regressor_id(q, qd, qdd, Y);
  double tau[planar2_DOF] = {0, 0};
  for (int i = 0; i < planar2_DOF; ++i)
    for (int k = 0; k < planar2_NUM_BASE_PARAMS; ++k) tau[i] += Y[i * planar2_NUM_BASE_PARAMS + k] * pi[k];

  std::printf("robot planar2: %d joints, %d base parameters\n", planar2_DOF, planar2_NUM_BASE_PARAMS);
  print("q", q, planar2_DOF);
  print("qd", qd, planar2_DOF);
  print("qdd", qdd, planar2_DOF);
  print("tau", tau, planar2_DOF);
  std::printf("installed robot puma560: %d joints, %d base parameters\n", puma560_DOF, puma560_NUM_BASE_PARAMS);
  return 0;
}
