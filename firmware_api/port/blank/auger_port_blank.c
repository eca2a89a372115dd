/*
 * auger_port_blank.c: the template port. Copy it for a board and replace each body marked
 * PORT with the board's own code. As it stands it needs no hardware, so that the Cortex-M4
 * image links and its size can be measured:
 *  - the clock is a software counter that auger_port_wait_cycle advances by one period;
 *  - the table is the array auger_port_table_blob[] that the build links in (a generated C
 *    file, see tests/firmware/make_blobs.cpp or `auger table header`);
 *  - the speed reading echoes the last command, power and flow are not measured (NaN);
 *  - published results and faults are kept in variables a debugger can watch.
 */
#include "auger_port.h"

#include <math.h>

/* PORT: the table in flash. Generated C file: const uint8_t auger_port_table_blob[] and
   const size_t auger_port_table_blob_len. */
extern const uint8_t auger_port_table_blob[];
extern const size_t auger_port_table_blob_len;

/* PORT: the conveyor (the paper's experimental screw: D 160 mm, d 70 mm, s 75 mm). */
#define PORT_OUTER_DIAMETER_M 0.160
#define PORT_SHAFT_DIAMETER_M 0.070
#define PORT_PITCH_M 0.075
#define PORT_CYCLE_US 10000u      /* 100 Hz control cycle */
#define PORT_REQUIRED_FLOW_KG_S 1.0

static uint32_t port_clock_us;
static double port_speed_rad_s;
volatile auger_fw_monitor_state_t auger_port_last_state;
volatile uint32_t auger_port_last_quality;
volatile int auger_port_last_fault;

uint32_t auger_port_clock_us(void) { return port_clock_us; /* PORT: a hardware timer */ }

void auger_port_wait_cycle(void) {
  port_clock_us += PORT_CYCLE_US; /* PORT: wait for the cycle timer or an RTOS tick */
}

int auger_port_keep_running(void) { return 1; }

int auger_port_table(const uint8_t **blob, size_t *len) {
  if (blob == NULL || len == NULL) return 1;
  *blob = auger_port_table_blob;
  *len = auger_port_table_blob_len;
  return 0;
}

void auger_port_config(auger_fw_config_t *cfg) {
  cfg->outer_diameter_m = PORT_OUTER_DIAMETER_M;
  cfg->shaft_diameter_m = PORT_SHAFT_DIAMETER_M;
  cfg->pitch_m = PORT_PITCH_M;
  cfg->residual_time_constant_s = 5.0;
  cfg->flow_band_kg_s = 0.1;
  cfg->power_band_W = 50.0;
  cfg->alarm_delay_s = 30.0;
  cfg->max_step_us = 10u * PORT_CYCLE_US;
  /* PORT: a table with scale_lag needs a static auger_fw_lag_t in cfg->lag_storage. */
}

double auger_port_required_flow_kg_s(void) { return PORT_REQUIRED_FLOW_KG_S; }

void auger_port_read(auger_fw_measurement_t *m) {
  /* PORT: encoder, power meter, weighing unit, hopper level sensor, hour counter. */
  m->speed_rad_s = port_speed_rad_s;
  m->power_W = (double)NAN;
  m->flow_kg_s = (double)NAN;
  m->hopper_level = 0.0;
  m->hours = 0.0;
}

void auger_port_set_speed(double speed_rad_s) { port_speed_rad_s = speed_rad_s; /* PORT: drive */ }

void auger_port_publish(const auger_fw_monitor_out_t *out) {
  auger_port_last_state = out->state; /* PORT: a CAN frame or the HMI */
  auger_port_last_quality = out->quality;
}

void auger_port_fault(auger_fw_status_t status) { auger_port_last_fault = (int)status; }
