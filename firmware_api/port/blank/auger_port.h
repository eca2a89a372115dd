/*
 * auger_port.h: what the example controller loop (examples/controller_loop.c) needs from the
 * board. A port implements these functions for one controller: its clock, where the table is
 * stored, its sensors and its drive. port/blank/auger_port_blank.c is the template to copy;
 * tests/firmware/sim_port.c is a port that simulates a plant on the host.
 *
 * Units are SI, as in auger_fw.h. None of these functions may allocate.
 */
#ifndef AUGER_PORT_H
#define AUGER_PORT_H

#include <stddef.h>
#include <stdint.h>

#include "auger_fw.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Free-running microsecond clock. It may wrap at 2^32; the loop takes unsigned differences. */
uint32_t auger_port_clock_us(void);

/** Blocks until the next control cycle is due (a timer tick, an RTOS delay). */
void auger_port_wait_cycle(void);

/** 0 when the loop should stop (on a controller: never; a host simulation: at its end). */
int auger_port_keep_running(void);

/**
 * Where the .augtab table is stored (flash, a memory-mapped partition). Sets *blob and *len
 * and returns 0, or returns non-zero when there is no table.
 */
int auger_port_table(const uint8_t **blob, size_t *len);

/**
 * The conveyor and the monitor's settings: fills the geometry, bands and delays of *cfg
 * (which the caller has set to auger_fw_config_default) and lag storage if the table needs it.
 */
void auger_port_config(auger_fw_config_t *cfg);

/** The required mass flow (operator set point or upstream demand), kg/s. */
double auger_port_required_flow_kg_s(void);

/** This cycle's readings; NaN for a reading that is missing or bad. */
void auger_port_read(auger_fw_measurement_t *m);

/** Commands the drive to a screw speed, rad/s. */
void auger_port_set_speed(double speed_rad_s);

/** Publishes one monitor result (CAN frame, HMI, log). */
void auger_port_publish(const auger_fw_monitor_out_t *out);

/** Reports a fault that stops the loop (init failed, no table): the status says why. */
void auger_port_fault(auger_fw_status_t status);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* AUGER_PORT_H */
