/*
 * auger_fw.h: the C99 API of the auger estimator for conveyor controllers.
 *
 * One header, the whole contract. The implementation (src/auger_fw.cpp) is a thin extern "C"
 * shim over the estimator core (auger::TableView, auger::Estimator, auger::LagFilter, the
 * speed suggestion and the residual monitor), so a controller computes exactly what the
 * workstation tools compute.
 *
 * Rules:
 *  - No heap, no global state, no exceptions. All state lives in an auger_fw_t that the caller
 *    provides (AUGER_FW_STORAGE_BYTES bytes, suitably aligned: declare it as an auger_fw_t).
 *  - The table is an .augtab blob (for example a const array in flash). auger_fw_init checks its
 *    CRC-32 and layout once and then reads it in place: it is never copied, and it must stay
 *    valid and unchanged for as long as the auger_fw_t is used.
 *  - Every fallible call returns an auger_fw_status_t. auger_fw_monitor_step cannot fail: bad
 *    readings give held or clamped outputs, quality flags and counters that the library never
 *    resets (only auger_fw_init zeroes them).
 *  - SI units everywhere: m, s, rad/s, kg/s, W. Conversions to rpm, t/h or kW are the caller's.
 *  - An initialised auger_fw_t holds pointers into itself: never copy or move it with memcpy or
 *    assignment; initialise each instance in place.
 *  - Not thread-safe: one auger_fw_t per control task, or a lock around it. Functions taking a
 *    const auger_fw_t * do not modify it and may run concurrently with each other.
 *
 * Extended models: a table whose metadata holds "effect: name p=v ..." lines (the effects
 * catalogue of DESIGN.md) is applied by every prediction. The dynamic effect scale_lag (the
 * weighed flow lags the screw) is applied by the monitor only, through a delay line that the
 * caller provides (auger_fw_config_t.lag_storage, AUGER_FW_LAG_STORAGE_BYTES bytes), so that
 * models without it stay within 1 KB of RAM.
 */
#ifndef AUGER_FW_H
#define AUGER_FW_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Version of this API; changes when a struct layout or a function's contract changes. */
#define AUGER_FW_API_VERSION 1

/** Most axes beyond D, d, s and n that a table may have (the estimator core's kMaxAxes - 4). */
#define AUGER_FW_MAX_EXTRA_AXES 4

/**
 * Bytes of the caller-provided state, for this target's pointer width. The implementation
 * checks at compile time that its state fits (static_assert), so a mismatch cannot link.
 */
#if UINTPTR_MAX > 0xFFFFFFFFu
#define AUGER_FW_STORAGE_BYTES 1280u
#else
#define AUGER_FW_STORAGE_BYTES 1016u
#endif

/** Bytes of the scale_lag delay line (256 samples of time and flow, see auger::LagFilter). */
#define AUGER_FW_LAG_STORAGE_BYTES 4160u

/** Status codes. Values 0..17 are those of auger::Status in the estimator core. */
typedef enum auger_fw_status {
  AUGER_FW_OK = 0,
  AUGER_FW_E_TRUNCATED = 1,         /**< blob shorter than its header says */
  AUGER_FW_E_BAD_MAGIC = 2,         /**< not an .augtab blob */
  AUGER_FW_E_BAD_VERSION = 3,       /**< .augtab format version this build cannot read */
  AUGER_FW_E_BAD_CHECKSUM = 4,      /**< CRC-32 mismatch: corrupt table */
  AUGER_FW_E_BAD_LAYOUT = 5,        /**< offsets or sizes inconsistent */
  AUGER_FW_E_TOO_MANY_AXES = 6,     /**< more axes than the core allows */
  AUGER_FW_E_TOO_MANY_CHANNELS = 7, /**< more channels than the core allows */
  AUGER_FW_E_NOT_MONOTONIC = 8,     /**< axis values not strictly increasing */
  AUGER_FW_E_NON_FINITE = 9,        /**< NaN or infinity in the table */
  AUGER_FW_E_MISSING_AXIS = 10,     /**< a required axis (D, d, s, n) is absent */
  AUGER_FW_E_MISSING_CHANNEL = 11,  /**< a required channel (Q, P) is absent */
  AUGER_FW_E_BAD_UNIT = 12,         /**< an axis or channel unit the core cannot convert */
  AUGER_FW_E_BAD_EFFECT = 13,       /**< an effect line of the metadata cannot be read */
  AUGER_FW_E_OUT_OF_RANGE = 14,     /**< query outside the grid and clamping not asked for */
  AUGER_FW_E_BAD_ARGUMENT = 15,     /**< NULL pointer, NaN or inconsistent argument */
  AUGER_FW_E_UNREACHABLE = 16,      /**< required flow not reachable within the speed limits */
  AUGER_FW_E_BAD_METADATA = 17,     /**< bulk_density_kg_m3 in the metadata is not a number in range */
  AUGER_FW_E_NOT_INITIALISED = 32,  /**< self was not initialised by a successful auger_fw_init */
  AUGER_FW_E_NEED_LAG_STORAGE = 33, /**< the model has scale_lag but no (or too small) lag storage */
  AUGER_FW_E_BAD_CONFIG = 34,       /**< a configuration value is out of its documented range */
  AUGER_FW_E_UNSUPPORTED = 35       /**< the function is not available in this build */
} auger_fw_status_t;

/**
 * Caller-provided state. Declare one per conveyor (static or on a long-lived stack frame);
 * its content is private. The union gives it the alignment of double, uint64_t and pointers.
 */
typedef struct auger_fw {
  union {
    unsigned char bytes[AUGER_FW_STORAGE_BYTES];
    double align_double;
    uint64_t align_u64;
    void *align_pointer;
  } opaque;
} auger_fw_t;

/** Caller-provided delay line for the scale_lag effect (see auger_fw_config_t.lag_storage). */
typedef struct auger_fw_lag {
  union {
    unsigned char bytes[AUGER_FW_LAG_STORAGE_BYTES];
    double align_double;
    uint64_t align_u64;
    void *align_pointer;
  } opaque;
} auger_fw_lag_t;

/** Configuration, read once by auger_fw_init (it keeps a copy; cfg may go away afterwards). */
typedef struct auger_fw_config {
  /* The conveyor. Its geometry must lie on the table's grid (or clamp_to_grid be set). */
  double outer_diameter_m; /**< screw outer diameter D, m (> 0) */
  double shaft_diameter_m; /**< shaft diameter d, m (>= 0) */
  double pitch_m;          /**< pitch s, m (> 0) */
  /** Values of the table's axes beyond D, d, s, n (e.g. fill), in the table's own units, in
      the table's axis order. Unused entries are ignored. */
  double extra[AUGER_FW_MAX_EXTRA_AXES];
  /** 0: a speed or geometry outside the grid is refused by auger_fw_predict with
      AUGER_FW_E_OUT_OF_RANGE. 1: it is clamped to the grid's edge and flagged in
      clamped_axes. (The monitor always clamps and flags.) */
  uint8_t clamp_to_grid;

  /* Monitor. */
  /** Time constant of the first-order smoothing of the residuals, s (>= 0; 0: no smoothing).
      The smoothing starts from 0 at the first residual. */
  double residual_time_constant_s;
  /** Band for the smoothed flow residual, kg/s: |r| above it is out of band (<= 0: not checked). */
  double flow_band_kg_s;
  /** Band for the smoothed power residual, W: |r| above it is out of band (<= 0: not checked). */
  double power_band_W;
  /** Continuous out-of-band time after which the monitor reports ALARM, s (>= 0), counted from
      the first step out of band (which counts 0): 0 raises ALARM at that step. */
  double alarm_delay_s;
  /** Largest dt_us that the monitor accepts as one step; a longer gap is clamped to it and
      flagged AUGER_FW_Q_DT_CLAMPED (0: no limit). */
  uint32_t max_step_us;

  /** Delay line for a model with scale_lag (NULL otherwise): an auger_fw_lag_t or any buffer
      of lag_storage_bytes >= AUGER_FW_LAG_STORAGE_BYTES, aligned like a double. It must stay
      valid as long as self is used. */
  void *lag_storage;
  size_t lag_storage_bytes;
} auger_fw_config_t;

/** Conditions of one operating point besides the speed (inputs of some effects). */
typedef struct auger_fw_conditions {
  double hopper_level; /**< 0..1 (hopper_shear) */
  double hours;        /**< operating hours of the conveyor (flight_wear) */
  double time_s;       /**< time since the start of the record, s (material_change) */
} auger_fw_conditions_t;

/** One prediction, with the model's effects and without them. */
typedef struct auger_fw_prediction {
  double flow_kg_s;      /**< mass flow with the model's static effects, kg/s */
  double power_W;        /**< drive power with the model's effects, W */
  double base_flow_kg_s; /**< the table alone, kg/s */
  double base_power_W;   /**< the table alone, W */
  uint32_t clamped_axes; /**< bit i set: table axis i was clamped to the grid */
} auger_fw_prediction_t;

/**
 * How well the conveyor uses its size and its power at one speed (auger_fw_predict_efficiency).
 * A quantity the table cannot give is NaN.
 */
typedef struct auger_fw_efficiency {
  /** Volumetric efficiency: the flow over rho_b pi/4 (D^2 - d^2) s n, rho_b the table's
      bulk_density_kg_m3 (NaN when it names none, or at speed 0). */
  double volumetric_efficiency;
  double volumetric_efficiency_std; /**< its standard error (the table's eta_v_std; NaN without it) */
  /** Power over flow, J/kg (divide by 3.6e3 for kWh/t); NaN where the flow is not positive. */
  double specific_energy_J_per_kg;
  double specific_energy_std_J_per_kg; /**< its standard error (the table's E_std_kWh_per_t) */
  double bulk_density_kg_m3;           /**< the table's bulk density (0: it names none) */
} auger_fw_efficiency_t;

/** Result of auger_fw_suggest. */
typedef struct auger_fw_suggestion {
  double speed_rad_s;              /**< suggested speed, rad/s */
  double flow_kg_s;                /**< flow at that speed, kg/s */
  double power_W;                  /**< power at that speed, W */
  double specific_energy_J_per_kg; /**< power / flow, J/kg (divide by 3.6e3 for kWh/t) */
  double max_flow_kg_s;            /**< the most the conveyor delivers within the limits, kg/s */
  double max_flow_speed_rad_s;     /**< the speed at which it does, rad/s */
} auger_fw_suggestion_t;

/** Facts about the loaded model. */
typedef struct auger_fw_info {
  double min_speed_rad_s;    /**< lowest speed of the table, rad/s */
  double max_speed_rad_s;    /**< highest speed of the table, rad/s */
  uint32_t axis_count;       /**< axes of the table */
  uint32_t extra_axis_count; /**< axes beyond D, d, s, n (entries of config.extra used) */
  uint32_t channel_count;    /**< channels of the table */
  uint32_t effect_count;     /**< effects of the extended model (0 for a plain table) */
  uint8_t has_scale_lag;     /**< 1 when the model holds scale_lag */
  size_t table_bytes;        /**< bytes of the blob that the table occupies */
} auger_fw_info_t;

/** One cycle of measurements. A non-finite value (NaN) marks a reading that is missing or bad. */
typedef struct auger_fw_measurement {
  double speed_rad_s;  /**< measured screw speed, rad/s */
  double power_W;      /**< measured drive power, W */
  double flow_kg_s;    /**< weighed mass flow, kg/s */
  double hopper_level; /**< 0..1; clamped to that range (NaN: no level sensor, as for
                            feed_head's and hopper_shear's form without one) */
  double hours;        /**< operating hours (NaN: 0) */
} auger_fw_measurement_t;

/** Quality flags of one monitor step (bits of auger_fw_monitor_out_t.quality). */
#define AUGER_FW_Q_NOT_INITIALISED 0x0001u /**< self not initialised: outputs are zero */
#define AUGER_FW_Q_SPEED_INVALID 0x0002u   /**< speed not finite: the last valid one is used */
#define AUGER_FW_Q_POWER_INVALID 0x0004u   /**< power not finite: residual 0, smoothing held */
#define AUGER_FW_Q_FLOW_INVALID 0x0008u    /**< flow not finite: residual 0, smoothing held */
#define AUGER_FW_Q_SPEED_CLAMPED 0x0010u   /**< speed or geometry outside the grid: clamped */
#define AUGER_FW_Q_INPUT_CLAMPED 0x0020u   /**< hopper level outside 0..1 or hours negative */
#define AUGER_FW_Q_DT_ZERO 0x0040u         /**< dt_us was 0: no time passed, filters held */
#define AUGER_FW_Q_DT_CLAMPED 0x0080u      /**< dt_us above max_step_us: clamped to it */
#define AUGER_FW_Q_MODEL_ERROR 0x0100u     /**< the model could not predict: previous kept */
#define AUGER_FW_Q_LAG_WARMUP 0x0200u      /**< scale_lag: less than tau has passed since start */

/** Monitor state of one step. */
typedef enum auger_fw_monitor_state {
  AUGER_FW_MON_OK = 0,          /**< smoothed residuals within their bands */
  AUGER_FW_MON_OUT_OF_BAND = 1, /**< out of band, out_of_band_s below alarm_delay_s */
  AUGER_FW_MON_ALARM = 2,       /**< out of band, out_of_band_s at alarm_delay_s or above */
  AUGER_FW_MON_NO_MODEL = 3     /**< not initialised, or no valid speed seen yet */
} auger_fw_monitor_state_t;

/** Counters since auger_fw_init; the library never resets them. They saturate at UINT32_MAX. */
typedef struct auger_fw_counters {
  uint32_t steps;             /**< calls of auger_fw_monitor_step */
  uint32_t speed_invalid;     /**< steps with AUGER_FW_Q_SPEED_INVALID */
  uint32_t power_invalid;     /**< steps with AUGER_FW_Q_POWER_INVALID */
  uint32_t flow_invalid;      /**< steps with AUGER_FW_Q_FLOW_INVALID */
  uint32_t clamped;           /**< steps with AUGER_FW_Q_SPEED_CLAMPED */
  uint32_t input_clamped;     /**< steps with AUGER_FW_Q_INPUT_CLAMPED */
  uint32_t dt_faults;         /**< steps with AUGER_FW_Q_DT_ZERO or AUGER_FW_Q_DT_CLAMPED */
  uint32_t model_errors;      /**< steps with AUGER_FW_Q_MODEL_ERROR */
  uint32_t out_of_band_steps; /**< steps in OUT_OF_BAND or ALARM */
  uint32_t alarms;            /**< entries into ALARM */
} auger_fw_counters_t;

/** Result of one monitor step. */
typedef struct auger_fw_monitor_out {
  double time_s;                    /**< monitor time: the sum of the steps' dt since init, s */
  double predicted_flow_kg_s;       /**< model flow at the measured speed, incl. scale_lag */
  double predicted_power_W;         /**< model power at the measured speed, W */
  double flow_residual_kg_s;        /**< measured - predicted flow of this step (0 if invalid) */
  double power_residual_W;          /**< measured - predicted power of this step (0 if invalid) */
  /** First-order smoothed flow residual, kg/s; 0 before the first valid one (the smoothing
      starts from 0), held while the flow reading is invalid. */
  double flow_residual_smooth_kg_s;
  double power_residual_smooth_W; /**< the same for the power residual, W */
  /** Time out of band since the first step out of band, s: 0 in band and at that step, then
      the sum of the following steps' dt (whole microseconds, so exact). */
  double out_of_band_s;
  uint32_t quality;                 /**< AUGER_FW_Q_* flags of this step */
  auger_fw_monitor_state_t state;   /**< OK, OUT_OF_BAND, ALARM or NO_MODEL */
  auger_fw_counters_t counters;     /**< the counters after this step */
} auger_fw_monitor_out_t;

/**
 * Fills *cfg with defaults: zero geometry (to be set), extra all 0, clamp_to_grid 0, residual
 * time constant 5 s, no bands (not checked), alarm delay 10 s, max_step_us 1000000, no lag
 * storage. Does nothing when cfg is NULL.
 */
void auger_fw_config_default(auger_fw_config_t *cfg);

/**
 * Initialises *self from a table blob: validates the blob (magic, version, layout, CRC-32,
 * monotonic axes, finite values; O(table_len)), resolves the axes D, d, s, n and the channels
 * Q, P, reads the effects of an extended model, checks the configuration, and zeroes the
 * monitor and its counters. The blob is read in place and must outlive self.
 * Returns AUGER_FW_OK, or the reason; on failure *self is left not initialised.
 * AUGER_FW_E_OUT_OF_RANGE: the configured geometry is off the grid and clamp_to_grid is 0.
 */
auger_fw_status_t auger_fw_init(auger_fw_t *self, const auger_fw_config_t *cfg,
                                const uint8_t *table_blob, size_t table_len);

/** Facts about the loaded model. AUGER_FW_E_NOT_INITIALISED or AUGER_FW_E_BAD_ARGUMENT. */
auger_fw_status_t auger_fw_get_info(const auger_fw_t *self, auger_fw_info_t *out);

/**
 * Predicts flow and power of the configured conveyor at speed_rad_s (rad/s), with the model's
 * static effects (scale_lag, being dynamic, only acts in the monitor). conditions may be NULL
 * (all zero). Multilinear interpolation over all axes; O(2^axes) plus a binary search per axis,
 * no heap. AUGER_FW_E_OUT_OF_RANGE outside the grid unless clamp_to_grid.
 */
auger_fw_status_t auger_fw_predict(const auger_fw_t *self, double speed_rad_s,
                                   const auger_fw_conditions_t *conditions,
                                   auger_fw_prediction_t *out);

/**
 * The volumetric efficiency and the specific energy of auger_fw_predict's flow and power at
 * the same speed and conditions (the model's static effects included), with the standard
 * errors that a DEM table carries (its relative error at that point). Same cost, same errors
 * as auger_fw_predict.
 */
auger_fw_status_t auger_fw_predict_efficiency(const auger_fw_t *self, double speed_rad_s,
                                              const auger_fw_conditions_t *conditions,
                                              auger_fw_efficiency_t *out);

/**
 * The speed in [min_speed_rad_s, max_speed_rad_s] (clipped to the table's speed range) that
 * delivers at least required_flow_kg_s with the least specific energy (power / flow), with the
 * model's static effects. AUGER_FW_E_UNREACHABLE when no speed delivers it: then
 * out->max_flow_kg_s and out->max_flow_speed_rad_s still say the most that can be delivered.
 * AUGER_FW_E_UNSUPPORTED in a build without the estimator core's speed suggestion.
 */
auger_fw_status_t auger_fw_suggest(const auger_fw_t *self, double required_flow_kg_s,
                                   double min_speed_rad_s, double max_speed_rad_s,
                                   auger_fw_suggestion_t *out);

/**
 * One monitor cycle: predicts flow and power at the measured speed (clamped to the grid),
 * passes the predicted flow through the model's scale_lag (its 256-sample delay line is fed at
 * most every tau / 254 s, so it spans tau at any cycle time; the lagged flow holds between
 * feedings), forms the residuals measured - predicted, smooths them (first order, exact for a
 * residual held over the step, from 0), and tracks how long the smoothed residuals stay out of
 * their bands (one timer: out of band when either is). The smoothing and the timer are the
 * estimator core's residual monitor (auger/estimator/residual_monitor.hpp), which the plant
 * logger uses too. dt_us is the time since the last step in microseconds. Cannot fail: with
 * bad input it holds or clamps and sets quality flags; with a NULL or uninitialised self it
 * only sets AUGER_FW_Q_NOT_INITIALISED in *out (out may not be NULL). Costs one prediction (two
 * with inlet_limit) and one exp(); no heap.
 */
void auger_fw_monitor_step(auger_fw_t *self, const auger_fw_measurement_t *in, uint32_t dt_us,
                           auger_fw_monitor_out_t *out);

/** The counters since init (zero for an uninitialised self). out must not be NULL. */
void auger_fw_get_counters(const auger_fw_t *self, auger_fw_counters_t *out);

/** Short English text of a status code (a string constant; never NULL). */
const char *auger_fw_status_text(auger_fw_status_t status);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* AUGER_FW_H */
