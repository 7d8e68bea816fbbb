/* Built by the consumer test with only `pkg-config --cflags --libs dynreg-puma560`: the C ABI of
   an installed robot, from C. Prints "puma560 <dof> <base params> <tau1>" for the nominal
   parameters at q = qd = qdd = 0 (gravity only). */
#include <stdio.h>

#include <puma560/puma560.h>

int main(void) {
  double theta[puma560_NUM_STD_PARAMS], pi[puma560_NUM_BASE_PARAMS], g[puma560_DOF];
  const double q[puma560_DOF] = {0, 0, 0, 0, 0, 0};
  puma560_nominal_standard_parameters(theta);
  puma560_base_parameters(theta, pi);
  puma560_gravity(q, pi, g);
  printf("puma560 %d %d %.6g\n", puma560_DOF, puma560_NUM_BASE_PARAMS, g[1]);
  return 0;
}
