/*
 * fw_api_test.c: the C API tested from C99, as a controller uses it (compiled with -Wconversion
 * -Werror; run on the host and under qemu-aarch64). Expected values come from the closed forms
 * of analytic.h and of the effects catalogue (DESIGN.md), not from the library.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analytic.h"
#include "auger_fw.h"
#include "fw_blobs.h"

#define RPM (2.0 * 3.14159265358979323846 / 60.0) /* rad/s per rpm */
#define TPH (1000.0 / 3600.0)                     /* kg/s per t/h */

static int failures;
static int checks;

static void check_(int ok, const char *what, const char *file, int line) {
  ++checks;
  if (!ok) {
    ++failures;
    fprintf(stderr, "%s:%d: CHECK failed: %s\n", file, line, what);
  }
}

static void check_near_(double a, double b, double tol, const char *what, const char *file, int line) {
  ++checks;
  if (!(fabs(a - b) <= tol)) {
    ++failures;
    fprintf(stderr, "%s:%d: CHECK_NEAR failed: %s: %.17g vs %.17g (tol %.3g)\n", file, line, what, a,
            b, tol);
  }
}

static void check_status_(auger_fw_status_t got, auger_fw_status_t want, const char *what,
                          const char *file, int line) {
  ++checks;
  if (got != want) {
    ++failures;
    fprintf(stderr, "%s:%d: %s: status %d (%s), expected %d (%s)\n", file, line, what, (int)got,
            auger_fw_status_text(got), (int)want, auger_fw_status_text(want));
  }
}

#define CHECK(c) check_((c) ? 1 : 0, #c, __FILE__, __LINE__)
#define CHECK_NEAR(a, b, tol) check_near_((a), (b), (tol), #a " ~ " #b, __FILE__, __LINE__)
#define CHECK_STATUS(got, want) check_status_((got), (want), #got, __FILE__, __LINE__)

static auger_fw_t fw;
static auger_fw_t fw_copy;
static auger_fw_lag_t lag;
static uint8_t scratch[8192];

/* Blob surgery for the status tests: the .augtab layout (tables/schema.md), little-endian. */
static uint32_t get_u32(const uint8_t *b, size_t at) {
  return (uint32_t)b[at] | ((uint32_t)b[at + 1u] << 8) | ((uint32_t)b[at + 2u] << 16) |
         ((uint32_t)b[at + 3u] << 24);
}

static void put_u32(uint8_t *b, size_t at, uint32_t v) {
  b[at] = (uint8_t)(v & 0xFFu);
  b[at + 1u] = (uint8_t)((v >> 8) & 0xFFu);
  b[at + 2u] = (uint8_t)((v >> 16) & 0xFFu);
  b[at + 3u] = (uint8_t)((v >> 24) & 0xFFu);
}

/* CRC-32 (IEEE, as zlib) of the blob with its CRC field read as zero, written into the field. */
static void refresh_crc(uint8_t *b, size_t n) {
  uint32_t crc = 0xFFFFFFFFu;
  size_t i;
  int bit;
  put_u32(b, 40u, 0u);
  for (i = 0; i < n; ++i) {
    crc ^= b[i];
    for (bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  put_u32(b, 40u, ~crc);
}

/* Offsets of axis a's descriptor, channel c's descriptor, and axis a's first point. */
static size_t axis_descriptor(size_t a) { return 64u + 48u * a; }
static size_t channel_descriptor(const uint8_t *b, size_t c) {
  return 64u + 48u * (size_t)get_u32(b, 16u) + 40u * c;
}
static size_t axis_points(const uint8_t *b, size_t a) {
  size_t at = get_u32(b, 12u), k;
  for (k = 0; k < a; ++k) at += 8u * (size_t)get_u32(b, axis_descriptor(k) + 40u);
  return at;
}

static void put_f64(uint8_t *b, size_t at, double v) { memcpy(b + at, &v, sizeof v); }

/* The paper's conveyor, on the grid. */
static auger_fw_config_t paper_config(void) {
  auger_fw_config_t c;
  auger_fw_config_default(&c);
  c.outer_diameter_m = 0.160;
  c.shaft_diameter_m = 0.070;
  c.pitch_m = 0.075;
  return c;
}

static double q_kg_s(double D_mm, double d_mm, double s_mm, double n_rpm) {
  return analytic_flow_tph(D_mm, d_mm, s_mm, n_rpm, 0.45) * TPH;
}

static double p_W(double D_mm, double n_rpm) { return analytic_power_interp_kW(D_mm, n_rpm) * 1e3; }

static void test_init_errors(void) {
  auger_fw_config_t c = paper_config();
  auger_fw_prediction_t p;
  auger_fw_info_t info;
  auger_fw_monitor_out_t out;
  auger_fw_counters_t counters;
  size_t n = fw_blob_base_len;

  CHECK(sizeof(auger_fw_t) == AUGER_FW_STORAGE_BYTES);
  CHECK(n <= sizeof scratch);
  CHECK_STATUS(auger_fw_init(NULL, &c, fw_blob_base, n), AUGER_FW_E_BAD_ARGUMENT);
  CHECK_STATUS(auger_fw_init(&fw, NULL, fw_blob_base, n), AUGER_FW_E_BAD_ARGUMENT);
  CHECK_STATUS(auger_fw_init(&fw, &c, NULL, n), AUGER_FW_E_BAD_ARGUMENT);

  /* After a failed init nothing works, and says why. */
  CHECK_STATUS(auger_fw_predict(&fw, 40.0 * RPM, NULL, &p), AUGER_FW_E_NOT_INITIALISED);
  CHECK_STATUS(auger_fw_get_info(&fw, &info), AUGER_FW_E_NOT_INITIALISED);
  auger_fw_monitor_step(&fw, NULL, 1000u, &out);
  CHECK(out.quality == AUGER_FW_Q_NOT_INITIALISED);
  CHECK(out.state == AUGER_FW_MON_NO_MODEL);
  auger_fw_monitor_step(NULL, NULL, 1000u, &out);
  CHECK(out.quality == AUGER_FW_Q_NOT_INITIALISED);
  auger_fw_get_counters(&fw, &counters);
  CHECK(counters.steps == 0u);

  /* Truncated, corrupt, foreign and future blobs. */
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, 63u), AUGER_FW_E_TRUNCATED);
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, n - 1u), AUGER_FW_E_TRUNCATED);
  memcpy(scratch, fw_blob_base, n);
  scratch[n - 3u] ^= 0x40u; /* a bit of the last value */
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_BAD_CHECKSUM);
  memcpy(scratch, fw_blob_base, n);
  scratch[0] = 'X';
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_BAD_MAGIC);
  memcpy(scratch, fw_blob_base, n);
  scratch[8] = 2u; /* format version 2 */
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_BAD_VERSION);
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_bad_effect, fw_blob_bad_effect_len), AUGER_FW_E_BAD_EFFECT);
  CHECK_STATUS(auger_fw_predict(&fw, 40.0 * RPM, NULL, &p), AUGER_FW_E_NOT_INITIALISED);

  /* Configuration. */
  c.outer_diameter_m = 0.0;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, n), AUGER_FW_E_BAD_CONFIG);
  c = paper_config();
  c.pitch_m = (double)NAN;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, n), AUGER_FW_E_BAD_CONFIG);
  c = paper_config();
  c.residual_time_constant_s = -1.0;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, n), AUGER_FW_E_BAD_CONFIG);
  c = paper_config();
  c.outer_diameter_m = 0.300; /* off the grid (150..200 mm) */
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, n), AUGER_FW_E_OUT_OF_RANGE);
  c.clamp_to_grid = 1u;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, n), AUGER_FW_OK);
  CHECK_STATUS(auger_fw_predict(&fw, 40.0 * RPM, NULL, &p), AUGER_FW_OK);
  CHECK((p.clamped_axes & 1u) != 0u); /* D is axis 0 */
  CHECK_NEAR(p.flow_kg_s, q_kg_s(200.0, 70.0, 75.0, 40.0), 1e-12);

  /* scale_lag needs its delay line. */
  c = paper_config();
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_lag, fw_blob_lag_len), AUGER_FW_E_NEED_LAG_STORAGE);
  c.lag_storage = &lag;
  c.lag_storage_bytes = sizeof lag - 8u;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_lag, fw_blob_lag_len), AUGER_FW_E_NEED_LAG_STORAGE);
  c.lag_storage_bytes = sizeof lag;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_lag, fw_blob_lag_len), AUGER_FW_OK);
  CHECK_STATUS(auger_fw_get_info(&fw, &info), AUGER_FW_OK);
  CHECK(info.has_scale_lag == 1u);
  CHECK(info.effect_count == 1u);

  /* A copied state is refused (it would read the original's table view). */
  c = paper_config();
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, n), AUGER_FW_OK);
  memcpy(&fw_copy, &fw, sizeof fw);
  CHECK_STATUS(auger_fw_predict(&fw_copy, 40.0 * RPM, NULL, &p), AUGER_FW_E_NOT_INITIALISED);
  CHECK_STATUS(auger_fw_predict(&fw, 40.0 * RPM, NULL, &p), AUGER_FW_OK);

  CHECK(strcmp(auger_fw_status_text(AUGER_FW_OK), "ok") == 0);
  CHECK(strstr(auger_fw_status_text(AUGER_FW_E_BAD_CHECKSUM), "CRC") != NULL);
  CHECK(strstr(auger_fw_status_text(AUGER_FW_E_BAD_METADATA), "bulk_density_kg_m3") != NULL);
  CHECK(strcmp(auger_fw_status_text((auger_fw_status_t)999), "unknown status") == 0);
}

static void test_predict(void) {
  static const double speeds_rpm[] = {20.0, 23.7, 30.0, 41.25, 50.0, 55.5, 64.9, 70.0};
  static const double geom[][3] = {{160.0, 70.0, 75.0}, {175.0, 65.0, 90.0}, {150.0, 60.0, 100.0}};
  auger_fw_config_t c;
  auger_fw_prediction_t p;
  auger_fw_info_t info;
  size_t g, i;

  for (g = 0; g < sizeof geom / sizeof geom[0]; ++g) {
    c = paper_config();
    c.outer_diameter_m = geom[g][0] * 1e-3;
    c.shaft_diameter_m = geom[g][1] * 1e-3;
    c.pitch_m = geom[g][2] * 1e-3;
    CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, fw_blob_base_len), AUGER_FW_OK);
    for (i = 0; i < sizeof speeds_rpm / sizeof speeds_rpm[0]; ++i) {
      const double n = speeds_rpm[i];
      const double q = q_kg_s(geom[g][0], geom[g][1], geom[g][2], n);
      const double pw = p_W(geom[g][0], n);
      CHECK_STATUS(auger_fw_predict(&fw, n * RPM, NULL, &p), AUGER_FW_OK);
      CHECK_NEAR(p.flow_kg_s, q, 1e-12 * (1.0 + q));
      CHECK_NEAR(p.power_W, pw, 1e-9 * (1.0 + pw));
      CHECK(p.base_flow_kg_s == p.flow_kg_s && p.base_power_W == p.power_W);
      CHECK(p.clamped_axes == 0u);
    }
  }

  /* The paper's conveyor at 70 rpm: Q = 1e-5 * 125 * 75 * 70 = 6.5625 t/h. */
  c = paper_config();
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, fw_blob_base_len), AUGER_FW_OK);
  CHECK_STATUS(auger_fw_predict(&fw, 70.0 * RPM, NULL, &p), AUGER_FW_OK);
  CHECK_NEAR(p.flow_kg_s / TPH, 6.5625, 1e-12);

  CHECK_STATUS(auger_fw_get_info(&fw, &info), AUGER_FW_OK);
  CHECK_NEAR(info.min_speed_rad_s, 20.0 * RPM, 1e-12);
  CHECK_NEAR(info.max_speed_rad_s, 70.0 * RPM, 1e-12);
  CHECK(info.axis_count == 4u && info.extra_axis_count == 0u && info.channel_count == 2u);
  CHECK(info.effect_count == 0u && info.has_scale_lag == 0u);
  CHECK(info.table_bytes == fw_blob_base_len);

  /* Outside the speed range: refused, or clamped to the edge and flagged. */
  CHECK_STATUS(auger_fw_predict(&fw, 80.0 * RPM, NULL, &p), AUGER_FW_E_OUT_OF_RANGE);
  CHECK_STATUS(auger_fw_predict(&fw, 10.0 * RPM, NULL, &p), AUGER_FW_E_OUT_OF_RANGE);
  CHECK_STATUS(auger_fw_predict(&fw, (double)NAN, NULL, &p), AUGER_FW_E_BAD_ARGUMENT);
  CHECK_STATUS(auger_fw_predict(&fw, 40.0 * RPM, NULL, NULL), AUGER_FW_E_BAD_ARGUMENT);
  c.clamp_to_grid = 1u;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, fw_blob_base_len), AUGER_FW_OK);
  CHECK_STATUS(auger_fw_predict(&fw, 80.0 * RPM, NULL, &p), AUGER_FW_OK);
  CHECK(p.clamped_axes == (1u << 3)); /* n is axis 3 */
  CHECK_NEAR(p.flow_kg_s, q_kg_s(160.0, 70.0, 75.0, 70.0), 1e-12);
}

/* Volumetric efficiency against rho_b pi/4 (D^2 - d^2) s n, energy as P / Q, by hand. */
static void test_efficiency(void) {
  const double pi = 3.14159265358979323846;
  auger_fw_config_t c = paper_config();
  auger_fw_efficiency_t e;
  double n;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_density, fw_blob_density_len), AUGER_FW_OK);
  for (n = 20.0; n <= 70.0; n += 12.5) {
    const double q = q_kg_s(160.0, 70.0, 75.0, n);
    const double plug = 1000.0 * pi / 4.0 * (0.160 * 0.160 - 0.070 * 0.070) * 0.075 * n / 60.0;
    CHECK_STATUS(auger_fw_predict_efficiency(&fw, n * RPM, NULL, &e), AUGER_FW_OK);
    CHECK_NEAR(e.volumetric_efficiency, q / plug, 1e-12);
    CHECK_NEAR(e.specific_energy_J_per_kg, p_W(160.0, n) / q, 1e-9 * p_W(160.0, n) / q);
    CHECK(e.bulk_density_kg_m3 == 1000.0);
    /* This table has no standard-error channels. */
    CHECK(e.volumetric_efficiency_std != e.volumetric_efficiency_std);
    CHECK(e.specific_energy_std_J_per_kg != e.specific_energy_std_J_per_kg);
  }
  CHECK_STATUS(auger_fw_predict_efficiency(&fw, 40.0 * RPM, NULL, NULL), AUGER_FW_E_BAD_ARGUMENT);
  CHECK_STATUS(auger_fw_predict_efficiency(&fw, 90.0 * RPM, NULL, &e), AUGER_FW_E_OUT_OF_RANGE);
  /* No bulk density: no volumetric efficiency, the energy still. */
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, fw_blob_base_len), AUGER_FW_OK);
  CHECK_STATUS(auger_fw_predict_efficiency(&fw, 50.0 * RPM, NULL, &e), AUGER_FW_OK);
  CHECK(e.volumetric_efficiency != e.volumetric_efficiency && e.bulk_density_kg_m3 == 0.0);
  CHECK_NEAR(e.specific_energy_J_per_kg, p_W(160.0, 50.0) / q_kg_s(160.0, 70.0, 75.0, 50.0), 1e-6);
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_bad_density, fw_blob_bad_density_len), AUGER_FW_E_BAD_METADATA);
  CHECK_STATUS(auger_fw_predict_efficiency(&fw, 50.0 * RPM, NULL, &e), AUGER_FW_E_NOT_INITIALISED);
}

static void test_effects(void) {
  auger_fw_config_t c = paper_config();
  auger_fw_conditions_t cond = {0.5, 100.0, 10.0};
  auger_fw_prediction_t p;
  auger_fw_info_t info;
  double n;

  /* scale_gain and drive_losses (DESIGN.md catalogue):
     Q = g Q_m + b = 1.1 Q_m + 0.2 t/h; P = P_m / eta + P0 + k n = P_m / 0.8 + 0.05 + 0.001 n kW. */
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_effects, fw_blob_effects_len), AUGER_FW_OK);
  for (n = 20.0; n <= 70.0; n += 6.25) {
    const double qm = analytic_flow_tph(160.0, 70.0, 75.0, n, 0.45);
    const double pm = analytic_power_interp_kW(160.0, n);
    CHECK_STATUS(auger_fw_predict(&fw, n * RPM, &cond, &p), AUGER_FW_OK);
    CHECK_NEAR(p.base_flow_kg_s, qm * TPH, 1e-12);
    CHECK_NEAR(p.base_power_W, pm * 1e3, 1e-9);
    CHECK_NEAR(p.flow_kg_s, (1.1 * qm + 0.2) * TPH, 1e-12);
    CHECK_NEAR(p.power_W, (pm / 0.8 + 0.05 + 0.001 * n) * 1e3, 1e-9);
  }
  CHECK_STATUS(auger_fw_get_info(&fw, &info), AUGER_FW_OK);
  CHECK(info.effect_count == 2u);

  /* inlet_limit n_c = 50 rpm, beta = 0.3: above n_c, Q = Q_m(n_c) + beta (Q_m(n) - Q_m(n_c)),
     P = P_m Q / Q_m; below, the base model. */
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_inlet, fw_blob_inlet_len), AUGER_FW_OK);
  for (n = 20.0; n <= 70.0; n += 2.5) {
    const double qm = analytic_flow_tph(160.0, 70.0, 75.0, n, 0.45);
    const double qc = analytic_flow_tph(160.0, 70.0, 75.0, 50.0, 0.45);
    const double pm = analytic_power_interp_kW(160.0, n);
    const double q = n > 50.0 ? qc + 0.3 * (qm - qc) : qm;
    CHECK_STATUS(auger_fw_predict(&fw, n * RPM, NULL, &p), AUGER_FW_OK);
    CHECK_NEAR(p.flow_kg_s, q * TPH, 1e-12);
    CHECK_NEAR(p.power_W, pm * (q / qm) * 1e3, 1e-9);
  }

  /* An extra axis (fill), set in the configuration: Q is proportional to fill / 0.45. */
  c.extra[0] = 0.5;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_fill, fw_blob_fill_len), AUGER_FW_OK);
  CHECK_STATUS(auger_fw_get_info(&fw, &info), AUGER_FW_OK);
  CHECK(info.axis_count == 5u && info.extra_axis_count == 1u);
  CHECK_STATUS(auger_fw_predict(&fw, 45.0 * RPM, NULL, &p), AUGER_FW_OK);
  CHECK_NEAR(p.flow_kg_s, analytic_flow_tph(160.0, 70.0, 75.0, 45.0, 0.5) * TPH, 1e-12);
  c.extra[0] = 0.9; /* outside 0.3..0.6 */
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_fill, fw_blob_fill_len), AUGER_FW_E_OUT_OF_RANGE);
}

/* The effects that read the conditions (DESIGN.md catalogue), in application order:
   flight_wear Q = Q_m (1 - w hours / 1000); hopper_shear P = P_m + c hopper_level;
   material_change P *= m from t0 on. Through predict (conditions given) and through the
   monitor (hopper level and hours measured, time = the monitor's clock). */
static void test_conditions(void) {
  const double w = 0.05, c_kW = 0.1, t0 = 100.0, m_factor = 1.2, n = 45.0;
  auger_fw_config_t c = paper_config();
  auger_fw_prediction_t p;
  auger_fw_measurement_t meas;
  auger_fw_monitor_out_t out;
  const double qm = analytic_flow_tph(160.0, 70.0, 75.0, n, 0.45);
  const double pm = analytic_power_interp_kW(160.0, n);
  int k;

  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_conditions, fw_blob_conditions_len), AUGER_FW_OK);
  {
    const auger_fw_conditions_t before = {0.8, 2000.0, 50.0}, after = {0.3, 500.0, 150.0};
    CHECK_STATUS(auger_fw_predict(&fw, n * RPM, &before, &p), AUGER_FW_OK);
    CHECK_NEAR(p.flow_kg_s, qm * (1.0 - w * 2000.0 / 1000.0) * TPH, 1e-12);
    CHECK_NEAR(p.power_W, (pm + c_kW * 0.8) * 1e3, 1e-9);
    CHECK_STATUS(auger_fw_predict(&fw, n * RPM, &after, &p), AUGER_FW_OK);
    CHECK_NEAR(p.flow_kg_s, qm * (1.0 - w * 500.0 / 1000.0) * TPH, 1e-12);
    CHECK_NEAR(p.power_W, (pm + c_kW * 0.3) * m_factor * 1e3, 1e-9);
    CHECK_STATUS(auger_fw_predict(&fw, n * RPM, NULL, &p), AUGER_FW_OK); /* all zero */
    CHECK_NEAR(p.flow_kg_s, qm * TPH, 1e-12);
    CHECK_NEAR(p.power_W, pm * 1e3, 1e-9);
  }
  meas.speed_rad_s = n * RPM;
  meas.power_W = (double)NAN;
  meas.flow_kg_s = (double)NAN;
  meas.hopper_level = 0.6;
  meas.hours = 1200.0;
  for (k = 1; k <= 120; ++k) { /* one step a second */
    const double t = (double)k;
    auger_fw_monitor_step(&fw, &meas, 1000000u, &out);
    CHECK_NEAR(out.predicted_flow_kg_s, qm * (1.0 - w * 1200.0 / 1000.0) * TPH, 1e-12);
    CHECK_NEAR(out.predicted_power_W, (pm + c_kW * 0.6) * (t >= t0 ? m_factor : 1.0) * 1e3, 1e-9);
  }
}

/* A missing hopper level (NaN) is no level sensor, as in the diagnosis: feed_head's form without
   one takes the level as 1 (Q = Q_m (1 + h_q), P = P_m (1 + h_p)), not 0; it is not flagged.
   A measured level 0.5 gives 1 + 0.5 h. */
static void test_missing_level(void) {
  const double n = 45.0, h_q = 0.2, h_p = 0.5;
  auger_fw_config_t c = paper_config();
  auger_fw_measurement_t meas;
  auger_fw_monitor_out_t out;
  const double qm = analytic_flow_tph(160.0, 70.0, 75.0, n, 0.45);
  const double pm = analytic_power_interp_kW(160.0, n);

  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_feed, fw_blob_feed_len), AUGER_FW_OK);
  meas.speed_rad_s = n * RPM;
  meas.power_W = pm * 1e3;
  meas.flow_kg_s = qm * TPH;
  meas.hopper_level = (double)NAN;
  meas.hours = 0.0;
  auger_fw_monitor_step(&fw, &meas, 1000000u, &out);
  CHECK(out.quality == 0u);
  CHECK_NEAR(out.predicted_flow_kg_s, qm * (1.0 + h_q) * TPH, 1e-12);
  CHECK_NEAR(out.predicted_power_W, pm * (1.0 + h_p) * 1e3, 1e-9);
  meas.hopper_level = 0.5;
  auger_fw_monitor_step(&fw, &meas, 1000000u, &out);
  CHECK_NEAR(out.predicted_flow_kg_s, qm * (1.0 + 0.5 * h_q) * TPH, 1e-12);
  CHECK_NEAR(out.predicted_power_W, pm * (1.0 + 0.5 * h_p) * 1e3, 1e-9);
}

/* Set when this build has no speed suggestion: `fw_api_test suggest` then exits with
   kSkipExitCode, which ctest reports as skipped. */
static int suggest_skipped = 0;
enum { kSkipExitCode = 77 };

static void test_suggest(void) {
  auger_fw_config_t c = paper_config();
  auger_fw_suggestion_t s;
  const double lo = 20.0 * RPM, hi = 70.0 * RPM;
  double q55, se50;
  auger_fw_status_t st;

  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, fw_blob_base_len), AUGER_FW_OK);
  st = auger_fw_suggest(&fw, 0.1, lo, hi, &s);
  if (st == AUGER_FW_E_UNSUPPORTED) {
    printf("SKIPPED: fw_api_test: speed suggestion not in this build\n");
    suggest_skipped = 1;
    return;
  }
  /* A small requirement: the least specific energy of the table is at the grid speed
     n = sqrt(a / e) = 50 rpm (analytic.h), SE = P/Q there. */
  CHECK_STATUS(st, AUGER_FW_OK);
  CHECK_NEAR(s.speed_rad_s / RPM, 50.0, 1e-6);
  se50 = p_W(160.0, 50.0) / q_kg_s(160.0, 70.0, 75.0, 50.0);
  CHECK_NEAR(s.specific_energy_J_per_kg, se50, 1e-9 * se50);
  CHECK_NEAR(s.specific_energy_J_per_kg, s.power_W / s.flow_kg_s, 1e-12 * se50);
  CHECK_NEAR(s.max_flow_speed_rad_s, hi, 1e-12);

  /* The flow of 55 rpm: between 50 and 60 rpm, P and Q are linear in n and the specific
     energy rises with n from the crossing on, so the answer is the crossing itself. */
  q55 = q_kg_s(160.0, 70.0, 75.0, 55.0);
  CHECK_STATUS(auger_fw_suggest(&fw, q55, lo, hi, &s), AUGER_FW_OK);
  CHECK_NEAR(s.speed_rad_s / RPM, 55.0, 1e-6);
  CHECK(s.flow_kg_s >= q55 * (1.0 - 1e-9));
  CHECK_NEAR(s.power_W, p_W(160.0, 55.0), 1e-6);

  /* Limits: only 60..70 rpm allowed. */
  CHECK_STATUS(auger_fw_suggest(&fw, 0.1, 60.0 * RPM, hi, &s), AUGER_FW_OK);
  CHECK_NEAR(s.speed_rad_s / RPM, 60.0, 1e-6);

  /* More than 70 rpm delivers: unreachable, with the most it can do. */
  CHECK_STATUS(auger_fw_suggest(&fw, 2.0 * q_kg_s(160.0, 70.0, 75.0, 70.0), lo, hi, &s),
               AUGER_FW_E_UNREACHABLE);
  CHECK_NEAR(s.max_flow_kg_s, q_kg_s(160.0, 70.0, 75.0, 70.0), 1e-12);
  CHECK_NEAR(s.max_flow_speed_rad_s, hi, 1e-12);
  CHECK_STATUS(auger_fw_suggest(&fw, -1.0, lo, hi, &s), AUGER_FW_E_BAD_ARGUMENT);
  CHECK_STATUS(auger_fw_suggest(&fw, 0.1, hi, lo, &s), AUGER_FW_E_BAD_ARGUMENT);
}

/* Residual smoothing and the out-of-band timer against their closed forms. */
static void test_monitor_band(void) {
  const uint32_t dt_us = 10000u;
  const double dt = 0.01, T = 2.0, offset_W = 60.0, offset_kg_s = 0.01, band = 30.0, delay = 5.0;
  const double n = 50.0;
  auger_fw_config_t c = paper_config();
  auger_fw_measurement_t m;
  auger_fw_monitor_out_t out;
  double t_cross = 2.0 * log(2.0); /* 60 (1 - exp(-t/2)) = 30 */
  double t_first_oob = -1.0, t_alarm = -1.0, t_back = -1.0;
  uint32_t oob_steps = 0u;
  int k;

  c.residual_time_constant_s = T;
  c.power_band_W = band;
  c.alarm_delay_s = delay;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, fw_blob_base_len), AUGER_FW_OK);
  m.speed_rad_s = n * RPM;
  m.hopper_level = 0.2;
  m.hours = 10.0;
  for (k = 1; k <= 1500; ++k) { /* 15 s with the offset, then 15 s without */
    const double t = dt * (double)k;
    const int on = k <= 1000;
    m.power_W = p_W(160.0, n) + (on ? offset_W : 0.0);
    m.flow_kg_s = q_kg_s(160.0, 70.0, 75.0, n) + (on ? offset_kg_s : 0.0);
    auger_fw_monitor_step(&fw, &m, dt_us, &out);
    CHECK(out.quality == 0u);
    CHECK_NEAR(out.time_s, t, 1e-9);
    CHECK_NEAR(out.predicted_power_W, p_W(160.0, n), 1e-9);
    CHECK_NEAR(out.power_residual_W, on ? offset_W : 0.0, 1e-9);
    if (on) {
      /* Exact for a residual held over each step: r(t) = r0 (1 - exp(-t/T)). */
      CHECK_NEAR(out.power_residual_smooth_W, offset_W * (1.0 - exp(-t / T)), 1e-9);
      CHECK_NEAR(out.flow_residual_smooth_kg_s, offset_kg_s * (1.0 - exp(-t / T)), 1e-12);
    } else {
      const double r10 = offset_W * (1.0 - exp(-10.0 / T));
      CHECK_NEAR(out.power_residual_smooth_W, r10 * exp(-(t - 10.0) / T), 1e-9);
    }
    if (out.state != AUGER_FW_MON_OK) ++oob_steps;
    if (out.state == AUGER_FW_MON_OUT_OF_BAND && t_first_oob < 0.0) t_first_oob = t;
    if (out.state == AUGER_FW_MON_ALARM && t_alarm < 0.0) t_alarm = t;
    if (t_alarm > 0.0 && out.state == AUGER_FW_MON_OK && t_back < 0.0) t_back = t;
    if (out.state == AUGER_FW_MON_OK) CHECK(out.out_of_band_s == 0.0);
  }
  /* Out of band from the first step past the crossing; alarm after delay more. */
  CHECK(t_first_oob > t_cross && t_first_oob <= t_cross + dt + 1e-9);
  CHECK(t_alarm >= t_first_oob + delay - dt - 1e-9 && t_alarm <= t_first_oob + delay + 1e-9);
  /* Back in band when 60 (1 - e^-5) e^(-(t-10)/2) falls to 30. */
  {
    const double t_in = 10.0 + T * log(offset_W * (1.0 - exp(-10.0 / T)) / band);
    CHECK(t_back > t_in && t_back <= t_in + dt + 1e-9);
  }
  CHECK(out.state == AUGER_FW_MON_OK);
  CHECK(out.counters.steps == 1500u);
  CHECK(out.counters.alarms == 1u);
  CHECK(out.counters.out_of_band_steps == oob_steps);
  CHECK(out.counters.power_invalid == 0u && out.counters.dt_faults == 0u);
}

static void test_monitor_quality(void) {
  auger_fw_config_t c = paper_config();
  auger_fw_measurement_t m;
  auger_fw_monitor_out_t out;
  auger_fw_counters_t counters;
  double held_W;

  c.residual_time_constant_s = 1.0;
  c.max_step_us = 100000u;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, fw_blob_base_len), AUGER_FW_OK);

  /* No speed yet: no model, all readings flagged. */
  auger_fw_monitor_step(&fw, NULL, 10000u, &out);
  CHECK(out.state == AUGER_FW_MON_NO_MODEL);
  CHECK(out.quality == (AUGER_FW_Q_SPEED_INVALID | AUGER_FW_Q_POWER_INVALID |
                        AUGER_FW_Q_FLOW_INVALID | AUGER_FW_Q_INPUT_CLAMPED));

  m.speed_rad_s = 40.0 * RPM;
  m.power_W = p_W(160.0, 40.0) + 20.0;
  m.flow_kg_s = q_kg_s(160.0, 70.0, 75.0, 40.0);
  m.hopper_level = 0.5;
  m.hours = 0.0;
  auger_fw_monitor_step(&fw, &m, 10000u, &out);
  CHECK(out.quality == 0u && out.state == AUGER_FW_MON_OK);
  CHECK_NEAR(out.power_residual_W, 20.0, 1e-9);
  held_W = out.power_residual_smooth_W;

  /* A bad power reading: no residual this step, and its smoothing is held. */
  m.power_W = (double)NAN;
  auger_fw_monitor_step(&fw, &m, 10000u, &out);
  CHECK(out.quality == AUGER_FW_Q_POWER_INVALID);
  CHECK(out.power_residual_W == 0.0 && out.power_residual_smooth_W == held_W);

  /* A bad speed: the last valid one is used. */
  m.power_W = p_W(160.0, 40.0) + 20.0;
  m.speed_rad_s = (double)INFINITY;
  auger_fw_monitor_step(&fw, &m, 10000u, &out);
  CHECK(out.quality == AUGER_FW_Q_SPEED_INVALID);
  CHECK_NEAR(out.predicted_flow_kg_s, q_kg_s(160.0, 70.0, 75.0, 40.0), 1e-12);

  /* Off the grid: clamped to 70 rpm and flagged. */
  m.speed_rad_s = 100.0 * RPM;
  auger_fw_monitor_step(&fw, &m, 10000u, &out);
  CHECK(out.quality == AUGER_FW_Q_SPEED_CLAMPED);
  CHECK_NEAR(out.predicted_flow_kg_s, q_kg_s(160.0, 70.0, 75.0, 70.0), 1e-12);

  /* Time: dt 0 holds the filters, a long gap is clamped to max_step_us. */
  m.speed_rad_s = 40.0 * RPM;
  auger_fw_monitor_step(&fw, &m, 10000u, &out);
  held_W = out.power_residual_smooth_W;
  CHECK_NEAR(out.time_s, 0.06, 1e-12);
  m.power_W = p_W(160.0, 40.0) + 500.0;
  auger_fw_monitor_step(&fw, &m, 0u, &out);
  CHECK(out.quality == AUGER_FW_Q_DT_ZERO);
  CHECK(out.power_residual_smooth_W == held_W);
  CHECK_NEAR(out.time_s, 0.06, 1e-12);
  auger_fw_monitor_step(&fw, &m, 5000000u, &out);
  CHECK(out.quality == AUGER_FW_Q_DT_CLAMPED);
  CHECK_NEAR(out.time_s, 0.16, 1e-12);
  CHECK_NEAR(out.power_residual_smooth_W, held_W + (500.0 - held_W) * (1.0 - exp(-0.1)), 1e-9);

  /* Hopper level outside 0..1 and negative hours are clamped and flagged. */
  m.hopper_level = 1.5;
  m.hours = -3.0;
  auger_fw_monitor_step(&fw, &m, 10000u, &out);
  CHECK(out.quality == AUGER_FW_Q_INPUT_CLAMPED);

  auger_fw_get_counters(&fw, &counters);
  CHECK(counters.steps == 9u);
  CHECK(counters.speed_invalid == 2u);
  CHECK(counters.power_invalid == 2u);
  CHECK(counters.flow_invalid == 1u);
  CHECK(counters.clamped == 1u);
  CHECK(counters.input_clamped == 2u);
  CHECK(counters.dt_faults == 2u);
  CHECK(counters.model_errors == 0u);
  CHECK(memcmp(&counters, &out.counters, sizeof counters) == 0);
}

/* scale_lag tau = 2 s, T = 1 s: after a speed step at t1 the predicted (weighed) flow stays at
   Q0 until t1 + tau and then follows Q1 + (Q0 - Q1) exp(-(t - t1 - tau + dt)/T) (the first
   order filter discretised exactly over steps of dt). Power is not lagged. */
static void test_monitor_lag(void) {
  const uint32_t dt_us = 10000u;
  const double dt = 0.01, tau = 2.0, T = 1.0, t1 = 5.0;
  const double q0 = q_kg_s(160.0, 70.0, 75.0, 30.0), q1 = q_kg_s(160.0, 70.0, 75.0, 60.0);
  auger_fw_config_t c = paper_config();
  auger_fw_measurement_t m;
  auger_fw_monitor_out_t out;
  int k;

  c.lag_storage = &lag;
  c.lag_storage_bytes = sizeof lag;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_lag, fw_blob_lag_len), AUGER_FW_OK);
  m.power_W = (double)NAN;
  m.flow_kg_s = (double)NAN;
  m.hopper_level = 0.0;
  m.hours = 0.0;
  for (k = 1; k <= 1500; ++k) {
    const double t = dt * (double)k;
    const double n = t < t1 - 1e-9 ? 30.0 : 60.0;
    m.speed_rad_s = n * RPM;
    auger_fw_monitor_step(&fw, &m, dt_us, &out);
    CHECK(((out.quality & AUGER_FW_Q_LAG_WARMUP) != 0u) == (t < tau - 1e-9));
    CHECK_NEAR(out.predicted_power_W, p_W(160.0, n), 1e-9);
    if (t < t1 + tau - 1e-9) {
      CHECK_NEAR(out.predicted_flow_kg_s, q0, 1e-12);
    } else {
      CHECK_NEAR(out.predicted_flow_kg_s, q1 + (q0 - q1) * exp(-(t - t1 - tau + dt) / T), 1e-9 * q1);
    }
  }
}

/* scale_lag tau = 60 s, T = 0 at 100 Hz: 6000 steps of delay, far more than the delay line's 256
   samples, which the monitor therefore feeds at tau / 254. The step must still arrive after
   tau, within two feeding intervals. */
static void test_monitor_lag_long(void) {
  const uint32_t dt_us = 10000u;
  const double dt = 0.01, tau = 60.0, t1 = 10.0, period = tau / 254.0;
  const double q0 = q_kg_s(160.0, 70.0, 75.0, 30.0), q1 = q_kg_s(160.0, 70.0, 75.0, 60.0);
  auger_fw_config_t c = paper_config();
  auger_fw_measurement_t m;
  auger_fw_monitor_out_t out;
  double t_arrival = -1.0;
  int k;

  c.lag_storage = &lag;
  c.lag_storage_bytes = sizeof lag;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_lag_long, fw_blob_lag_long_len), AUGER_FW_OK);
  m.power_W = (double)NAN;
  m.flow_kg_s = (double)NAN;
  m.hopper_level = 0.0;
  m.hours = 0.0;
  for (k = 1; k <= 8000; ++k) {
    const double t = dt * (double)k;
    m.speed_rad_s = (t < t1 - 1e-9 ? 30.0 : 60.0) * RPM;
    auger_fw_monitor_step(&fw, &m, dt_us, &out);
    if (t_arrival < 0.0 && fabs(out.predicted_flow_kg_s - q1) < 1e-12) t_arrival = t;
    if (t_arrival < 0.0) CHECK_NEAR(out.predicted_flow_kg_s, q0, 1e-12);
  }
  CHECK(t_arrival >= t1 + tau - 1e-9);
  /* The line is fed every ceil(period / dt) steps: the n1 sample is at most one feeding late,
     and the output updates at most one feeding after it is due. */
  CHECK(t_arrival <= t1 + tau + 2.0 * (period + dt) + 1e-9);
  CHECK_NEAR(out.predicted_flow_kg_s, q1, 1e-12);
}

/* Every init status the table can cause, each from a base blob changed in one place (with its
   CRC made valid again, so that the check behind the CRC is the one that answers). */
static void test_init_table_statuses(void) {
  auger_fw_config_t c = paper_config();
  const size_t n = fw_blob_base_len;
  size_t at;

  CHECK(get_u32(fw_blob_base, 16u) == 4u && get_u32(fw_blob_base, 20u) == 2u);
  CHECK(memcmp(fw_blob_base + axis_descriptor(3u), "n_rpm", 6u) == 0);
  CHECK(memcmp(fw_blob_base + channel_descriptor(fw_blob_base, 1u), "P_kW", 5u) == 0);
  CHECK(get_u32(fw_blob_base, axis_descriptor(0u) + 40u) >= 2u);

  memcpy(scratch, fw_blob_base, n); /* D's first two points swapped */
  at = axis_points(scratch, 0u);
  {
    double d0, d1;
    memcpy(&d0, scratch + at, 8u);
    memcpy(&d1, scratch + at + 8u, 8u);
    CHECK(d0 < d1);
    put_f64(scratch, at, d1);
    put_f64(scratch, at + 8u, d0);
  }
  refresh_crc(scratch, n);
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_NOT_MONOTONIC);

  memcpy(scratch, fw_blob_base, n); /* an axis count above the core's limit, and zero */
  put_u32(scratch, 16u, 9u);
  refresh_crc(scratch, n);
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_TOO_MANY_AXES);
  put_u32(scratch, 16u, 0u);
  refresh_crc(scratch, n);
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_TOO_MANY_AXES);

  memcpy(scratch, fw_blob_base, n); /* a channel count above 16, and zero */
  put_u32(scratch, 20u, 17u);
  refresh_crc(scratch, n);
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_TOO_MANY_CHANNELS);
  put_u32(scratch, 20u, 0u);
  refresh_crc(scratch, n);
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_TOO_MANY_CHANNELS);

  memcpy(scratch, fw_blob_base, n); /* n_rpm renamed x_rpm: no speed axis */
  scratch[axis_descriptor(3u)] = 'x';
  refresh_crc(scratch, n);
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_MISSING_AXIS);

  memcpy(scratch, fw_blob_base, n); /* P_kW renamed X_kW: no power channel */
  scratch[channel_descriptor(scratch, 1u)] = 'X';
  refresh_crc(scratch, n);
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_MISSING_CHANNEL);

  memcpy(scratch, fw_blob_base, n); /* D's unit "mm" made "zz" */
  scratch[axis_descriptor(0u) + 24u] = 'z';
  scratch[axis_descriptor(0u) + 25u] = 'z';
  refresh_crc(scratch, n);
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_BAD_UNIT);

  memcpy(scratch, fw_blob_base, n); /* a NaN axis point, the speed axis's last (a NaN first point
                                        is answered NOT_MONOTONIC: test_table_view.cpp) */
  put_f64(scratch, axis_points(scratch, 3u) + 8u * ((size_t)get_u32(scratch, axis_descriptor(3u) + 40u) - 1u),
          (double)NAN);
  refresh_crc(scratch, n);
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_E_NON_FINITE);

  /* The surgery itself leaves a good blob good. */
  memcpy(scratch, fw_blob_base, n);
  refresh_crc(scratch, n);
  CHECK(memcmp(scratch, fw_blob_base, n) == 0);
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_OK);
}

/* The flow band alone (power band off): the same first-order timing as the power band's. */
static void test_monitor_flow_band(void) {
  const uint32_t dt_us = 10000u;
  const double dt = 0.01, T = 2.0, offset_kg_s = 0.02, band = 0.01, delay = 3.0, n = 40.0;
  const double t_cross = T * log(2.0); /* 0.02 (1 - exp(-t/2)) = 0.01 */
  auger_fw_config_t c = paper_config();
  auger_fw_measurement_t m;
  auger_fw_monitor_out_t out;
  double t_first_oob = -1.0, t_alarm = -1.0;
  int k;

  c.residual_time_constant_s = T;
  c.flow_band_kg_s = band;
  c.power_band_W = 0.0;
  c.alarm_delay_s = delay;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, fw_blob_base_len), AUGER_FW_OK);
  m.speed_rad_s = n * RPM;
  m.hopper_level = 0.2;
  m.hours = 10.0;
  for (k = 1; k <= 1000; ++k) {
    const double t = dt * (double)k;
    m.power_W = p_W(160.0, n) + 500.0; /* far off, but its band is off */
    m.flow_kg_s = q_kg_s(160.0, 70.0, 75.0, n) + offset_kg_s;
    auger_fw_monitor_step(&fw, &m, dt_us, &out);
    if (out.state == AUGER_FW_MON_OUT_OF_BAND && t_first_oob < 0.0) t_first_oob = t;
    if (out.state == AUGER_FW_MON_ALARM && t_alarm < 0.0) t_alarm = t;
  }
  CHECK(out.quality == 0u);
  CHECK(t_first_oob > t_cross && t_first_oob <= t_cross + dt + 1e-9);
  CHECK(t_alarm >= t_first_oob + delay - dt - 1e-9 && t_alarm <= t_first_oob + delay + 1e-9);
  CHECK(out.state == AUGER_FW_MON_ALARM);
  CHECK(out.counters.alarms == 1u);

  /* The same flow within a band twice as wide never leaves it. */
  c.flow_band_kg_s = 2.0 * offset_kg_s;
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, fw_blob_base_len), AUGER_FW_OK);
  for (k = 1; k <= 1000; ++k) auger_fw_monitor_step(&fw, &m, dt_us, &out);
  CHECK(out.state == AUGER_FW_MON_OK);
  CHECK(out.counters.out_of_band_steps == 0u);
}

/* A table whose power is finite in kW but not in W (1e306 kW): the model cannot predict, the
   step says AUGER_FW_Q_MODEL_ERROR and counts it, and no prediction is made up. */
static void test_monitor_model_error(void) {
  const size_t n = fw_blob_base_len;
  const size_t axes = get_u32(fw_blob_base, 16u);
  const size_t values = axis_points(fw_blob_base, axes);
  const size_t count = (size_t)(get_u32(fw_blob_base, 32u));
  auger_fw_config_t c = paper_config();
  auger_fw_measurement_t m;
  auger_fw_monitor_out_t out;
  size_t i;
  int k;

  memcpy(scratch, fw_blob_base, n);
  for (i = 1u; i < count; i += 2u) put_f64(scratch, values + 8u * i, 1e306); /* P_kW: channel 1 of 2 */
  refresh_crc(scratch, n);
  CHECK_STATUS(auger_fw_init(&fw, &c, scratch, n), AUGER_FW_OK);
  m.speed_rad_s = 40.0 * RPM;
  m.power_W = 1000.0;
  m.flow_kg_s = 0.5;
  m.hopper_level = 0.2;
  m.hours = 10.0;
  for (k = 0; k < 5; ++k) auger_fw_monitor_step(&fw, &m, 10000u, &out);
  CHECK((out.quality & AUGER_FW_Q_MODEL_ERROR) != 0u);
  CHECK(out.counters.model_errors == 5u);
  CHECK(out.state == AUGER_FW_MON_NO_MODEL);
  CHECK(out.predicted_power_W == 0.0);

  /* The base table: no model error. */
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, n), AUGER_FW_OK);
  auger_fw_monitor_step(&fw, &m, 10000u, &out);
  CHECK((out.quality & AUGER_FW_Q_MODEL_ERROR) == 0u);
  CHECK(out.counters.model_errors == 0u);
}

/* Counters saturate at UINT32_MAX. 2^32 steps are hours of test, so the counters are found in the
   opaque storage by their value (a pattern of distinct counts made by real steps), set just below
   the limit, and stepped past it. */
static void test_counter_saturation(void) {
  auger_fw_config_t c = paper_config();
  auger_fw_measurement_t m;
  auger_fw_monitor_out_t out;
  auger_fw_counters_t now;
  size_t at, found = 0u, where = 0u;
  int k;

  c.power_band_W = 1.0;
  c.alarm_delay_s = 0.0;
  c.residual_time_constant_s = 0.0; /* the smoothed residual is the residual */
  CHECK_STATUS(auger_fw_init(&fw, &c, fw_blob_base, fw_blob_base_len), AUGER_FW_OK);
  m.speed_rad_s = 40.0 * RPM;
  m.power_W = p_W(160.0, 40.0) + 1e4;
  m.flow_kg_s = q_kg_s(160.0, 70.0, 75.0, 40.0);
  m.hopper_level = 0.2;
  m.hours = 10.0;
  for (k = 0; k < 3; ++k) auger_fw_monitor_step(&fw, &m, 10000u, &out);
  m.power_W = (double)NAN; /* 2 steps with the power invalid */
  for (k = 0; k < 2; ++k) auger_fw_monitor_step(&fw, &m, 10000u, &out);
  m.power_W = p_W(160.0, 40.0) + 1e4;
  m.hopper_level = 2.0; /* 4 steps with the input clamped */
  for (k = 0; k < 4; ++k) auger_fw_monitor_step(&fw, &m, 10000u, &out);
  auger_fw_get_counters(&fw, &now);
  CHECK(now.steps == 9u && now.power_invalid == 2u && now.input_clamped == 4u);
  for (at = 0u; at + sizeof now <= sizeof fw; ++at) {
    if (memcmp((const uint8_t *)&fw + at, &now, sizeof now) == 0) {
      ++found;
      where = at;
    }
  }
  CHECK(found == 1u);
  if (found != 1u) return;
  now.steps = UINT32_MAX - 1u;
  now.power_invalid = UINT32_MAX - 1u;
  now.input_clamped = UINT32_MAX;
  now.out_of_band_steps = UINT32_MAX - 1u;
  now.alarms = UINT32_MAX;
  memcpy((uint8_t *)&fw + where, &now, sizeof now);
  m.power_W = (double)NAN;
  for (k = 0; k < 3; ++k) auger_fw_monitor_step(&fw, &m, 10000u, &out);
  auger_fw_get_counters(&fw, &now);
  CHECK(now.steps == UINT32_MAX);
  CHECK(now.power_invalid == UINT32_MAX);
  CHECK(now.input_clamped == UINT32_MAX);
  m.power_W = p_W(160.0, 40.0); /* back in band, then out again: a new entry into ALARM */
  m.hopper_level = 0.2;
  auger_fw_monitor_step(&fw, &m, 10000u, &out);
  CHECK(out.state == AUGER_FW_MON_OK);
  m.power_W = p_W(160.0, 40.0) + 1e4;
  for (k = 0; k < 3; ++k) auger_fw_monitor_step(&fw, &m, 10000u, &out);
  auger_fw_get_counters(&fw, &now);
  CHECK(now.steps == UINT32_MAX);
  CHECK(now.out_of_band_steps == UINT32_MAX);
  CHECK(now.alarms == UINT32_MAX);
  CHECK(out.state == AUGER_FW_MON_ALARM);
}

/* `fw_api_test` runs every test but the speed suggestion; `fw_api_test suggest` runs that one
   alone, as its own ctest entry, so that a build without it reports a skip, not a pass. */
int main(int argc, char **argv) {
  if (argc > 1 && strcmp(argv[1], "suggest") == 0) {
    test_suggest();
    printf("fw_api_test suggest: %d checks, %d failures\n", checks, failures);
    if (failures != 0) return 1;
    return suggest_skipped ? kSkipExitCode : 0;
  }
  test_init_errors();
  test_init_table_statuses();
  test_predict();
  test_efficiency();
  test_effects();
  test_conditions();
  test_missing_level();
  test_monitor_band();
  test_monitor_flow_band();
  test_monitor_model_error();
  test_counter_saturation();
  test_monitor_quality();
  test_monitor_lag();
  test_monitor_lag_long();
  printf("fw_api_test: %d checks, %d failures (storage %u bytes, sizeof(void *) %u)\n", checks,
         failures, (unsigned)AUGER_FW_STORAGE_BYTES, (unsigned)sizeof(void *));
  return failures == 0 ? 0 : 1;
}
