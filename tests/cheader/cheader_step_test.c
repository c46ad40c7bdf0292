/* C99 test of the step functions in the generated observer headers (cheader_gen.cpp): replays a
 * C++ runtime's reference run and requires every C output (X_hat, the disturbance estimates d
 * and, scheduled, the gain speed) to match it to 1e-12 of max(|reference|, S) at every step, S the
 * entry's nominal scale written in the reference file (moto::nominal_scales at 80 km/h: 1 rad,
 * 22 m/s, 75-79 rad/s, the static loads 1.5 kN; obs::nominal_scale of each disturbance; 22 m/s
 * for the gain speed): the unit of "relative" of every trajectory comparison in moto.
 * Usage: cheader_step_test MODE REFERENCE with MODE
 *   fixed      bike_gain.h      BIKE_start / BIKE_step        vs obs::DiscreteObserver
 *   aug        bike_aug.h       AUG_start / AUG_step          vs obs::AugmentedDiscreteObserver
 *   sched      bike_sched.h     SCHED_start / SCHED_step      vs obs::AugmentedScheduledObserver (NA = 0)
 *   aug_sched  bike_aug_sched.h ASCHED_start / ASCHED_step    vs obs::AugmentedScheduledObserver
 * A scheduled run must also visit both clamps and every bracket of the grid (else it does not
 * test the interpolation).
 *
 * Tolerance. The two sides evaluate the same products with the same operands (the header carries
 * the C++ runtime's precomposed matrices bit for bit, %.17g, and the blend (1 - w) a + w b is the
 * same expression on both sides), but may sum each row in another order (and, where a compiler
 * contracts a * b + c, round the blend or a product once instead of twice): a row sums
 * n = NZ + 2 NU + NY = 30 (14 states, imu set) to 36 (20 states) products whose magnitudes are of
 * the order of that state's scale S (they are contributions to it), so a step differs by at most
 * ~n u S = 36 x 1.1e-16 S = 4e-15 S (u = 2^-53). Through the recursion:
 *  - 14-state fixed: the error dynamics contract by |z|max = 0.965 per step (the design's largest
 *    discrete eigenvalue, printed by `moto design`): at most 4e-15 / (1 - 0.965) = 1.1e-13 S;
 *  - augmented and scheduled: the slowest augmented modes have |z| = 1 - 2.5e-8 (pole -4.9e-6
 *    1/s, docs/observer.md sec. 11) and do not contract within a run; rounding to nearest is
 *    unbiased, so the difference grows like sqrt(N) x 4e-15 S = 1.1e-13 S for N = 800 (the
 *    all-aligned worst case, N x 4e-15 = 3e-12, is not reached by unbiased rounding). In a
 *    scheduled run v_x also selects the blend, which is Lipschitz in v_x (entries move by
 *    |P[b] - P[a]| dv / (SPEEDS[b] - SPEEDS[a]), grid spacing >= 5.6 m/s) and X* enters both
 *    z = X_hat - X* and X_hat = X* + z, so a difference dv changes the next estimate by O(dv):
 *    it is not amplified.
 * 1e-12 is 9 times these estimates. Measured worst (docs/observer.md sec. 7): <= 7.6e-16 with
 * GCC in ISO C mode (no contraction; both scheduled forms bit-identical), <= 3.8e-15 with
 * -mfma -ffp-contract=fast. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bike_aug.h"
#include "bike_aug_sched.h"
#include "bike_gain.h"
#include "bike_sched.h"

#define MAXN 64 /* any NZ, NU, NY, NE of the four headers */

/* One sample: u_prev NULL at sample 0; writes the NE outputs compared with the reference. */
typedef void (*StepFn)(double* state, const double* u_prev, const double* u, const double* y, double* out);

static void fixed_step(double* z, const double* u_prev, const double* u, const double* y, double* out) {
  if (u_prev)
    BIKE_step(z, u_prev, u, y, out);
  else
    BIKE_start(z, u, y, out);
}
static void aug_step(double* z, const double* u_prev, const double* u, const double* y, double* out) {
  int i;
  if (u_prev)
    AUG_step(z, u_prev, u, y, out);
  else
    AUG_start(z, u, y, out);
  for (i = AUG_NX; i < AUG_NZ; ++i) out[i] = z[i]; /* d */
}
static void sched_step(double* xs, const double* u_prev, const double* u, const double* y, double* out) {
  const double v = u_prev ? SCHED_step(xs, u_prev, u, y) : SCHED_start(xs, u, y);
  memcpy(out, xs, sizeof(double) * SCHED_NZ);
  out[SCHED_NZ] = v;
}
static void aug_sched_step(double* xs, const double* u_prev, const double* u, const double* y, double* out) {
  const double v = u_prev ? ASCHED_step(xs, u_prev, u, y) : ASCHED_start(xs, u, y);
  memcpy(out, xs, sizeof(double) * ASCHED_NZ);
  out[ASCHED_NZ] = v;
}

static int read_doubles(FILE* f, double* v, int n) {
  int i;
  for (i = 0; i < n; ++i)
    if (fscanf(f, "%lf", &v[i]) != 1) return 0;
  return 1;
}

/* hits[0..ns]: steps whose gain speed was at the lower clamp, inside each bracket, at the upper clamp. */
static int visits_every_bracket(const int* hits, int ns) {
  int i;
  for (i = 0; i <= ns; ++i)
    if (hits[i] == 0) {
      fprintf(stderr, "the scheduled run never used bracket %d of %d (0: lower clamp, %d: upper clamp)\n", i, ns, ns);
      return 0;
    }
  return 1;
}

/* Replays the reference run through `step`; speeds (NS entries) for the scheduled forms, else NULL. */
static int replay(FILE* f, int nz, int nu, int ny, int ne, StepFn step, const double* speeds, int ns) {
  double state[MAXN], scale[MAXN], u[MAXN], u_prev[MAXN], y[MAXN], want[MAXN], got[MAXN], worst = 0.0;
  int N, n_z, n_u, n_y, n_e, k, i, hits[MAXN] = {0};
  if (fscanf(f, "%d %d %d %d %d", &N, &n_z, &n_u, &n_y, &n_e) != 5 || n_z != nz || n_u != nu || n_y != ny ||
      n_e != ne || N < 1 || ne > MAXN || !read_doubles(f, state, nz) || !read_doubles(f, scale, ne)) {
    fprintf(stderr, "reference file does not match the header\n");
    return 1;
  }
  for (k = 0; k < N; ++k) {
    if (!read_doubles(f, u, nu) || !read_doubles(f, y, ny) || !read_doubles(f, want, ne)) return 1;
    step(state, k == 0 ? 0 : u_prev, u, y, got);
    for (i = 0; i < nu; ++i) u_prev[i] = u[i];
    for (i = 0; i < ne; ++i) {
      const double e = fabs(got[i] - want[i]) / (fabs(want[i]) > scale[i] ? fabs(want[i]) : scale[i]);
      if (e > worst) worst = e;
      if (!(e <= 1e-12)) {
        fprintf(stderr, "step %d, output %d: C %.17g vs C++ %.17g (relative %.3g > 1e-12)\n", k, i, got[i], want[i], e);
        return 1;
      }
    }
    if (speeds) {
      /* 0: at the lower clamp, b in 1 .. ns-1: in (SPEEDS[b-1], SPEEDS[b]], ns: at the upper clamp */
      const double v = want[ne - 1];
      int b = 1;
      if (v <= speeds[0])
        b = 0;
      else if (v >= speeds[ns - 1])
        b = ns;
      else
        while (v > speeds[b]) ++b;
      ++hits[b];
    }
  }
  if (speeds && !visits_every_bracket(hits, ns)) return 1;
  printf("C step matches the C++ observer over %d steps: worst relative difference %.3g\n", N, worst);
  return 0;
}

int main(int argc, char** argv) {
  FILE* f;
  int rc = 2;
  if (argc != 3 || !(f = fopen(argv[2], "r"))) {
    fprintf(stderr, "usage: cheader_step_test fixed|aug|sched|aug_sched REFERENCE\n");
    return 2;
  }
  if (!strcmp(argv[1], "fixed") && BIKE_HAS_DISCRETE)
    rc = replay(f, BIKE_NZ, BIKE_NU, BIKE_NY, BIKE_NZ, fixed_step, 0, 0);
  else if (!strcmp(argv[1], "aug") && AUG_HAS_DISCRETE)
    rc = replay(f, AUG_NZ, AUG_NU, AUG_NY, AUG_NZ, aug_step, 0, 0);
  else if (!strcmp(argv[1], "sched"))
    rc = replay(f, SCHED_NZ, SCHED_NU, SCHED_NY, SCHED_NZ + 1, sched_step, SCHED_SPEEDS, SCHED_NS);
  else if (!strcmp(argv[1], "aug_sched"))
    rc = replay(f, ASCHED_NZ, ASCHED_NU, ASCHED_NY, ASCHED_NZ + 1, aug_sched_step, ASCHED_SPEEDS, ASCHED_NS);
  else
    fprintf(stderr, "unknown mode '%s'\n", argv[1]);
  fclose(f);
  return rc;
}
