/*
 * analytic.h: the closed-form model behind the firmware tests' tables (C99, also included by
 * the C++ blob generator and the differential test), so that the tests check the firmware
 * against formulas rather than against the estimator's own output.
 *
 * Flow is a product of functions of one variable each, linear in D, d, s and n:
 *   Q_tph = kQ * (D_mm - d_mm / 2) * s_mm * n_rpm * fill / 0.45
 * so multilinear interpolation reproduces it exactly everywhere inside the grid. Power is
 *   P_kW = (D_mm / 160) * (a + b * n_rpm + e * n_rpm^2)
 * whose quadratic term in n is interpolated linearly between grid speeds; the tests form that
 * piecewise-linear reference by hand (analytic_power_interp_kW). With a = 0.05 and e = 2e-5
 * the specific energy P/Q at the grid speeds is least at n = sqrt(a/e) = 50 rpm.
 */
#ifndef AUGER_TEST_FW_ANALYTIC_H
#define AUGER_TEST_FW_ANALYTIC_H

#define ANALYTIC_KQ 1.0e-5
#define ANALYTIC_PA 0.05
#define ANALYTIC_PB 0.002
#define ANALYTIC_PE 2.0e-5

/* The grid of the test tables. */
#define ANALYTIC_N_D 3
#define ANALYTIC_N_DS 2
#define ANALYTIC_N_S 2
#define ANALYTIC_N_N 6
#define ANALYTIC_N_FILL 2
#define ANALYTIC_D_MM {150.0, 160.0, 200.0}
#define ANALYTIC_DS_MM {60.0, 70.0}
#define ANALYTIC_S_MM {75.0, 100.0}
#define ANALYTIC_N_RPM {20.0, 30.0, 40.0, 50.0, 60.0, 70.0}
#define ANALYTIC_FILL {0.3, 0.6}

static inline double analytic_flow_tph(double D_mm, double d_mm, double s_mm, double n_rpm,
                                       double fill) {
  return ANALYTIC_KQ * (D_mm - 0.5 * d_mm) * s_mm * n_rpm * (fill / 0.45);
}

static inline double analytic_power_node_kW(double D_mm, double n_rpm) {
  return (D_mm / 160.0) * (ANALYTIC_PA + ANALYTIC_PB * n_rpm + ANALYTIC_PE * n_rpm * n_rpm);
}

/* The power as the table holds it: exact at grid speeds, linear in n between them (and
   linear in D, which the formula is anyway). */
static inline double analytic_power_interp_kW(double D_mm, double n_rpm) {
  static const double n[ANALYTIC_N_N] = ANALYTIC_N_RPM;
  int i = 0;
  double f;
  while (i < ANALYTIC_N_N - 2 && n_rpm > n[i + 1]) ++i;
  f = (n_rpm - n[i]) / (n[i + 1] - n[i]);
  return (1.0 - f) * analytic_power_node_kW(D_mm, n[i]) + f * analytic_power_node_kW(D_mm, n[i + 1]);
}

#endif /* AUGER_TEST_FW_ANALYTIC_H */
