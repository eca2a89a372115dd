/*
 * sim_port.c: a port (port/blank/auger_port.h) that runs the example controller loop on the
 * host against a simulated plant, and checks what the loop does:
 *  - required flow 1.0 kg/s (3.6 t/h): on the paper's conveyor Q = 0.09375 n t/h (analytic.h),
 *    so 38.4 rpm delivers it, and the least specific energy above that is at 50 rpm;
 *  - the plant is the model, plus 80 W of extra drive power from t = 60 s (a worn bearing):
 *    with a 5 s residual filter and a 50 W band the monitor leaves the band at
 *    60 + 5 ln(80/30) = 64.90 s and raises the alarm 30 s later;
 *  - at t = 120 s the set point goes to 6 t/h: 64 rpm delivers it, and since the specific
 *    energy rises above 50 rpm the loop must command 64 rpm.
 * Test code: it may print and exit, which the firmware sources may not.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "analytic.h"
#include "auger_port.h"

extern const uint8_t auger_port_table_blob[];
extern const size_t auger_port_table_blob_len;

#define RPM (2.0 * 3.14159265358979323846 / 60.0)
#define TPH (1000.0 / 3600.0)
#define CYCLE_US 10000u
#define END_S 150.0

static uint32_t clock_us = 4294000000u; /* wraps at about 1 s: the loop must not notice */
static double sim_time_s;
static double speed_rad_s;
static double speed_at_30s = -1.0, speed_at_end = -1.0;
static double t_out_of_band = -1.0, t_alarm = -1.0;
static int fault = -1;
static int published;
static uint32_t last_steps;
static uint32_t last_quality_or;

uint32_t auger_port_clock_us(void) { return clock_us; }

void auger_port_wait_cycle(void) {
  clock_us += CYCLE_US;
  sim_time_s += (double)CYCLE_US / 1e6;
}

static int expect(int ok, const char *what) {
  if (!ok) fprintf(stderr, "fw_example_test: FAILED: %s\n", what);
  return ok ? 0 : 1;
}

int auger_port_keep_running(void) {
  int failures = 0;
  if (sim_time_s < END_S - 1e-9 && fault < 0) return 1;
  printf("fw_example_test: speed %.4f rpm at 30 s, %.4f rpm at the end; out of band at %.2f s, "
         "alarm at %.2f s; %d cycles\n",
         speed_at_30s / RPM, speed_at_end / RPM, t_out_of_band, t_alarm, published);
  failures += expect(fault < 0, "init succeeded");
  failures += expect(fabs(speed_at_30s / RPM - 50.0) < 1e-3, "50 rpm for 3.6 t/h");
  failures += expect(fabs(speed_at_end / RPM - 64.0) < 1e-3, "64 rpm for 6 t/h");
  failures += expect(t_out_of_band > 64.88 && t_out_of_band < 64.93, "out of band at 64.90 s");
  failures += expect(t_alarm > 94.88 && t_alarm < 94.93, "alarm 30 s later");
  failures += expect(last_steps == (uint32_t)published, "one monitor step per cycle");
  failures += expect((last_quality_or & ~(uint32_t)AUGER_FW_Q_FLOW_INVALID) == 0u,
                     "no quality flags but the missing first flow reading");
  exit(failures == 0 ? 0 : 1);
}

int auger_port_table(const uint8_t **blob, size_t *len) {
  *blob = auger_port_table_blob;
  *len = auger_port_table_blob_len;
  return 0;
}

void auger_port_config(auger_fw_config_t *cfg) {
  cfg->outer_diameter_m = 0.160;
  cfg->shaft_diameter_m = 0.070;
  cfg->pitch_m = 0.075;
  cfg->residual_time_constant_s = 5.0;
  cfg->power_band_W = 50.0;
  cfg->flow_band_kg_s = 0.05;
  cfg->alarm_delay_s = 30.0;
  cfg->max_step_us = 10u * CYCLE_US;
}

double auger_port_required_flow_kg_s(void) { return sim_time_s < 120.0 - 1e-9 ? 1.0 : 6.0 * TPH; }

void auger_port_read(auger_fw_measurement_t *m) {
  const double n = speed_rad_s / RPM;
  m->speed_rad_s = speed_rad_s;
  m->power_W = analytic_power_interp_kW(160.0, n) * 1e3 + (sim_time_s >= 60.0 - 1e-9 ? 80.0 : 0.0);
  /* The scale has no reading in the very first cycle. */
  m->flow_kg_s = published == 0 ? (double)NAN : analytic_flow_tph(160.0, 70.0, 75.0, n, 0.45) * TPH;
  m->hopper_level = 0.5;
  m->hours = 1000.0;
}

void auger_port_set_speed(double s) { speed_rad_s = s; }

void auger_port_publish(const auger_fw_monitor_out_t *out) {
  ++published;
  last_steps = out->counters.steps;
  last_quality_or |= out->quality;
  if (fabs(sim_time_s - 30.0) < 1e-6) speed_at_30s = speed_rad_s;
  speed_at_end = speed_rad_s;
  if (out->state != AUGER_FW_MON_OK && t_out_of_band < 0.0) t_out_of_band = out->time_s;
  if (out->state == AUGER_FW_MON_ALARM && t_alarm < 0.0) t_alarm = out->time_s;
}

void auger_port_fault(auger_fw_status_t status) {
  fault = (int)status;
  fprintf(stderr, "fw_example_test: fault %d: %s\n", fault, auger_fw_status_text(status));
  sim_time_s = END_S;
}
