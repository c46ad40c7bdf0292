/* C99 test of the step function in the generated observer header (bike_gain.h, prefix BIKE):
 * replays the C++ runtime's reference run (bike_reference.txt) and requires the C estimate to
 * match it to 1e-12 of max(1, |X_hat_i|) in every state at every step.
 * Tolerance: both sides sum the same NX + 2 NU + NY = 30 products per state in a different order,
 * ~30 eps = 7e-15 of the summed magnitudes per step; the error dynamics contract by the largest
 * discrete observer eigenvalue |z| = 0.965 (docs/observer.md sec. 4), so the accumulated
 * difference stays below 7e-15 / (1 - 0.965) ~ 2e-13 of the state's scale; 1e-12 leaves a factor 5. */
#include <math.h>
#include <stdio.h>

#include "bike_gain.h"

int main(int argc, char** argv) {
  FILE* f;
  int N, nx, nu, ny, k, i;
  double x[BIKE_NX], u[BIKE_NU], u_prev[BIKE_NU], y[BIKE_NY], X_ref[BIKE_NX], X_hat[BIKE_NX];
  double worst = 0.0;
  if (argc != 2 || !(f = fopen(argv[1], "r"))) {
    fprintf(stderr, "usage: cheader_step_test bike_reference.txt\n");
    return 2;
  }
  if (fscanf(f, "%d %d %d %d", &N, &nx, &nu, &ny) != 4 || nx != BIKE_NX || nu != BIKE_NU || ny != BIKE_NY ||
      N < 1 || !BIKE_HAS_DISCRETE) {
    fprintf(stderr, "reference file does not match the header\n");
    return 1;
  }
  for (i = 0; i < BIKE_NX; ++i)
    if (fscanf(f, "%lf", &x[i]) != 1) return 1;
  for (k = 0; k < N; ++k) {
    for (i = 0; i < BIKE_NU; ++i)
      if (fscanf(f, "%lf", &u[i]) != 1) return 1;
    for (i = 0; i < BIKE_NY; ++i)
      if (fscanf(f, "%lf", &y[i]) != 1) return 1;
    for (i = 0; i < BIKE_NX; ++i)
      if (fscanf(f, "%lf", &X_ref[i]) != 1) return 1;
    if (k == 0)
      BIKE_start(x, u, y, X_hat); /* sample 0: the update of the prior */
    else
      BIKE_step(x, u_prev, u, y, X_hat);
    for (i = 0; i < BIKE_NU; ++i) u_prev[i] = u[i];
    for (i = 0; i < BIKE_NX; ++i) {
      const double scale = fabs(X_ref[i]) > 1.0 ? fabs(X_ref[i]) : 1.0;
      const double e = fabs(X_hat[i] - X_ref[i]) / scale;
      if (e > worst) worst = e;
      if (!(e <= 1e-12)) {
        fprintf(stderr, "step %d, state %d: C %.17g vs C++ %.17g (relative %.3g > 1e-12)\n", k, i, X_hat[i],
                X_ref[i], e);
        return 1;
      }
    }
  }
  fclose(f);
  printf("C step matches the C++ observer over %d steps: worst relative difference %.3g\n", N, worst);
  return 0;
}
