/*
 * controller_loop.c: an example controller loop over auger_fw.h, in C99.
 *
 * At start: load the table from the port's storage, pick the speed that delivers the required
 * flow with the least specific energy, and command it. Each cycle: read speed, power and flow,
 * run the monitor, publish residuals and status, and pick a new speed when the set point
 * changes. The loop never allocates; all state is the static auger_fw_t below.
 *
 * The board is behind port/blank/auger_port.h: the same file runs on the Cortex-M4 image (blank
 * port) and on the host against a simulated plant (tests/firmware/sim_port.c).
 */
#include <stddef.h>
#include <stdint.h>

#include "auger_fw.h"
#include "auger_port.h"

/* The library's state: sized by AUGER_FW_STORAGE_BYTES, owned here, no heap. */
static auger_fw_t conveyor;

/* Picks and commands the speed for a required flow. Where the flow cannot be reached, runs at
   the speed of most flow. Returns the status of the suggestion. */
static auger_fw_status_t command_speed(const auger_fw_info_t *info, double required_kg_s) {
  auger_fw_suggestion_t s;
  const auger_fw_status_t st =
      auger_fw_suggest(&conveyor, required_kg_s, info->min_speed_rad_s, info->max_speed_rad_s, &s);
  if (st == AUGER_FW_OK) {
    auger_port_set_speed(s.speed_rad_s);
  } else if (st == AUGER_FW_E_UNREACHABLE) {
    auger_port_set_speed(s.max_flow_speed_rad_s);
  } else {
    /* No suggestion in this build or a bad set point: hold the lowest speed of the table. */
    auger_port_set_speed(info->min_speed_rad_s);
  }
  return st;
}

int main(void) {
  auger_fw_config_t cfg;
  const uint8_t *blob = NULL;
  size_t len = 0u;
  auger_fw_info_t info;
  auger_fw_status_t st;
  double required_kg_s;
  uint32_t last_us;

  auger_fw_config_default(&cfg);
  auger_port_config(&cfg);
  if (auger_port_table(&blob, &len) != 0) {
    auger_port_fault(AUGER_FW_E_BAD_ARGUMENT);
    return 1;
  }
  st = auger_fw_init(&conveyor, &cfg, blob, len);
  if (st == AUGER_FW_OK) st = auger_fw_get_info(&conveyor, &info);
  if (st != AUGER_FW_OK) {
    auger_port_fault(st);
    return 1;
  }

  required_kg_s = auger_port_required_flow_kg_s();
  (void)command_speed(&info, required_kg_s);

  last_us = auger_port_clock_us();
  while (auger_port_keep_running()) {
    auger_fw_measurement_t m;
    auger_fw_monitor_out_t out;
    uint32_t now_us;
    double want_kg_s;

    auger_port_wait_cycle();
    now_us = auger_port_clock_us();
    auger_port_read(&m);
    /* Unsigned difference: right across a wrap of the 32-bit clock. */
    auger_fw_monitor_step(&conveyor, &m, now_us - last_us, &out);
    last_us = now_us;
    auger_port_publish(&out);

    want_kg_s = auger_port_required_flow_kg_s();
    if (want_kg_s != required_kg_s) {
      required_kg_s = want_kg_s;
      (void)command_speed(&info, required_kg_s);
    }
  }
  return 0;
}
