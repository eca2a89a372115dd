// The shipped sample's generator (sample.hpp): its DBC, a one-screw table, the candump log with
// the documented effects and noise, and the writer that will not overwrite a file that differs.
#include "auger/logger/plant/sample.hpp"

#include <linux/can.h>
#include <linux/can/error.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <random>
#include <stdexcept>

#include "auger/estimator/table.hpp"
#include "auger/logger/can/candump.hpp"
#include "auger/logger/can/dbc.hpp"
#include "auger/logger/can/decoder.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"

namespace auger::logger {

namespace {

constexpr std::uint32_t kDriveId = 0x101;
constexpr std::uint32_t kHopperId = 0x301;
constexpr std::uint32_t kCommandId = 0x201;
constexpr std::uint32_t kScaleId = 0x18FF5010;  // 29-bit, J1939-style

// Normal deviates from std::mt19937 (whose output the standard fixes) by Box-Muller, so that
// the sample is the same with every standard library.
class Noise {
 public:
  explicit Noise(std::uint32_t seed) : rng_(seed) {}
  double normal() {
    const double u1 = (static_cast<double>(rng_()) + 1.0) / 4294967297.0;
    const double u2 = static_cast<double>(rng_()) / 4294967296.0;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937 rng_;
};

std::string sample_dbc() {
  const std::string scale_id = std::to_string(kScaleId | 0x80000000u);
  return "VERSION \"auger sample conveyor 1\"\n"
         "\n"
         "NS_ :\n"
         "    CM_\n"
         "    BA_DEF_\n"
         "    BA_\n"
         "    VAL_\n"
         "\n"
         "BS_:\n"
         "\n"
         "BU_: Drive Scale Hopper Controller\n"
         "\n"
         "BO_ " + std::to_string(kDriveId) + " DriveStatus: 8 Drive\n"
         " SG_ MotorSpeed : 0|16@1+ (0.1,0) [0|6553.5] \"rpm\" Controller\n"
         " SG_ Torque : 16|16@1- (0.01,0) [-327.68|327.67] \"Nm\" Controller\n"
         " SG_ Power : 32|16@1+ (0.001,0) [0|65.535] \"kW\" Controller\n"
         " SG_ DriveState : 48|8@1+ (1,0) [0|255] \"\" Controller\n"
         "\n"
         "BO_ " + scale_id + " ScaleStatus: 8 Scale\n"
         " SG_ Flow : 7|16@0+ (0.001,0) [0|65.535] \"t/h\" Controller\n"
         " SG_ Totalizer : 23|32@0+ (0.001,0) [0|4294967.295] \"t\" Controller\n"
         "\n"
         "BO_ " + std::to_string(kHopperId) + " HopperStatus: 8 Hopper\n"
         " SG_ Page M : 0|8@1+ (1,0) [0|1] \"\" Controller\n"
         " SG_ Level m0 : 8|16@1+ (0.1,0) [0|100] \"%\" Controller\n"
         " SG_ Hours m1 : 8|32@1+ (0.01,0) [0|42949672.95] \"h\" Controller\n"
         "\n"
         "BO_ " + std::to_string(kCommandId) + " SpeedCommand: 2 Controller\n"
         " SG_ SpeedSetpoint : 0|16@1+ (0.1,0) [0|6553.5] \"rpm\" Drive\n"
         "\n"
         "CM_ SG_ " + scale_id + " Flow \"Weighed flow, after the transport delay and the scale filter\";\n"
         "CM_ BO_ " + std::to_string(kCommandId) + " \"Suggested speed from the auger logger (sent only when enabled)\";\n"
         "BA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 10000;\n"
         "BA_DEF_DEF_ \"GenMsgCycleTime\" 0;\n"
         "BA_ \"GenMsgCycleTime\" BO_ " + std::to_string(kDriveId) + " 50;\n"
         "BA_ \"GenMsgCycleTime\" BO_ " + scale_id + " 100;\n"
         "BA_ \"GenMsgCycleTime\" BO_ " + std::to_string(kHopperId) + " 500;\n"
         "VAL_ " + std::to_string(kDriveId) + " DriveState 0 \"off\" 1 \"running\" 2 \"fault\" ;\n";
}

void put(const DbcMessage& m, const char* signal, double value, CanFrame* f) {
  const int i = m.find_signal(signal);
  if (i < 0) throw std::logic_error(std::string("sample DBC has no signal ") + signal);
  const DbcSignal& s = m.signals[static_cast<std::size_t>(i)];
  insert_raw(s, physical_to_raw(s, value), f->data, f->len);
}

}  // namespace

Table make_sample_table(const SampleSpec& spec) {
  Table t;
  t.axes.push_back({"D_mm", "mm", {spec.D_mm}});
  t.axes.push_back({"d_mm", "mm", {spec.d_mm}});
  t.axes.push_back({"s_mm", "mm", {spec.s_mm}});
  TableAxis n{"n_rpm", "rpm", {}};
  for (int rpm = 10; rpm <= 150; rpm += 10) n.values.push_back(rpm);
  t.axes.push_back(n);
  t.channels.push_back({"Q_tph", "tph"});
  t.channels.push_back({"P_kW", "kW"});
  const double rho = 800.0, phi0 = 0.35, n_fall = 400.0, lambda = 4.0, c_kW = 2e-5;
  const double area = kPi / 4.0 * (mm_to_m(spec.D_mm) * mm_to_m(spec.D_mm) - mm_to_m(spec.d_mm) * mm_to_m(spec.d_mm));
  for (double rpm : n.values) {
    const double phi = phi0 * (1.0 - rpm / n_fall);
    const double q = rho * phi * area * mm_to_m(spec.s_mm) * rpm / 60.0;  // kg/s
    const double p = q * spec.L_m * kGravity_m_s2 * lambda + kW_to_W(c_kW * rpm * rpm);
    t.values.push_back(kg_s_to_tph(q));
    t.values.push_back(W_to_kW(p));
  }
  t.metadata.emplace_back("material", "sample bulk solid, rho 800 kg/m3");
  t.metadata.emplace_back("source", "auger sample-plant: basic volumetric method, fill 0.35(1 - n/400 rpm), "
                                    "P = Q L g lambda (lambda 4) + 2e-5 kW/rpm^2 n^2");
  t.metadata.emplace_back("L_m", format_significant(spec.L_m, 10));
  return t;
}

SampleFiles make_sample(const Estimator& estimator, const SampleSpec& spec_in,
                        const std::string& table_path_in_plant) {
  SampleFiles out;
  SampleSpec spec = spec_in;
  const double n_lo = rad_s_to_rpm(estimator.min_speed_rad_s());
  const double n_hi = rad_s_to_rpm(estimator.max_speed_rad_s());
  if (spec.steps_rpm.empty()) {
    for (double f : {0.15, 0.4, 0.65, 0.9, 0.5}) spec.steps_rpm.push_back(std::round(n_lo + f * (n_hi - n_lo)));
  }
  if (spec.min_speed_rpm <= 0.0) spec.min_speed_rpm = n_lo;
  if (spec.max_speed_rpm <= 0.0) spec.max_speed_rpm = n_hi;
  out.dbc = sample_dbc();
  const DbcDatabase dbc = parse_dbc(out.dbc, "conveyor.dbc");
  const DbcMessage& drive = *dbc.find(kDriveId, false);
  const DbcMessage& scale = *dbc.find(kScaleId, true);
  const DbcMessage& hopper = *dbc.find(kHopperId, false);

  double length_factor = 1.0, table_L = 0.0;
  if (table_length_m(estimator.table(), &table_L)) length_factor = spec.L_m / table_L;
  auto model = [&](double rpm, double* q_tph, double* p_kW) {
    Query q;
    q.outer_diameter_m = mm_to_m(spec.D_mm);
    q.shaft_diameter_m = mm_to_m(spec.d_mm);
    q.pitch_m = mm_to_m(spec.s_mm);
    q.speed_rad_s = rpm_to_rad_s(rpm);
    Prediction p;
    if (estimator.predict(q, OutOfRange::kClamp, &p) != Status::kOk) {
      throw std::runtime_error("sample: the table does not cover the sample conveyor's geometry");
    }
    *q_tph = kg_s_to_tph(p.flow_kg_s);
    *p_kW = W_to_kW(p.power_W) * length_factor;
  };

  if (spec.required_flow_tph <= 0.0) {
    double q = 0.0, p = 0.0;
    model(n_lo + 0.7 * (n_hi - n_lo), &q, &p);
    spec.required_flow_tph = std::round(q * 10.0) / 10.0;
  }
  out.plant_toml =
      "# Plant file of the auger sample conveyor (made by `auger sample-plant`).\n"
      "name = \"sample conveyor\"\n"
      "dbc = \"conveyor.dbc\"\n"
      "table = \"" + table_path_in_plant + "\"\n"
      "\n[geometry]\n"
      "D_mm = " + format_significant(spec.D_mm, 10) + "\nd_mm = " + format_significant(spec.d_mm, 10) +
      "\ns_mm = " + format_significant(spec.s_mm, 10) + "\nL_m = " + format_significant(spec.L_m, 10) + "\n"
      "\n[operation]\n"
      "required_flow_tph = " + format_significant(spec.required_flow_tph, 10) + "\n"
      "min_speed_rpm = " + format_significant(spec.min_speed_rpm, 10) +
      "\nmax_speed_rpm = " + format_significant(spec.max_speed_rpm, 10) + "\n"
      "\n[signals]          # \"Message.Signal\" in the DBC\n"
      "speed = \"DriveStatus.MotorSpeed\"\n"
      "power = \"DriveStatus.Power\"\n"
      "flow = \"ScaleStatus.Flow\"\n"
      "hopper_level = \"HopperStatus.Level\"\n"
      "hours = \"HopperStatus.Hours\"\n"
      "\n[monitor]\n"
      "sample_period_s = 0.1\n"
      "flow_delay_s = " + format_significant(spec.tau_s, 10) + "      # transport delay screw -> scale\n"
      "smoothing_s = 2.0\n"
      "Q_band_tph = 0.3\n"
      "P_band_kW = 0.15\n"
      "band_hold_s = 8.0\n"
      "\n[suggestion]\n"
      "send = false              # publish the suggested speed on the bus\n"
      "signal = \"SpeedCommand.SpeedSetpoint\"\n"
      "period_s = 1.0\n";

  Noise noise(spec.seed);
  const long long tick_us = 10000;  // simulation step; every period is a multiple of it
  const long long drive_us = std::llround(spec.drive_period_s * 1e6);
  const long long scale_us = std::llround(spec.scale_period_s * 1e6);
  const long long hopper_us = std::llround(spec.hopper_period_s * 1e6);
  const long long end_us = std::llround(spec.step_s * static_cast<double>(spec.steps_rpm.size()) * 1e6);
  const long long start_us = std::llround(spec.start_time_s * 1e6);
  std::vector<double> speed_history;  // rpm per tick
  double n = spec.steps_rpm.empty() ? 0.0 : spec.steps_rpm.front();
  double q_scale = 0.0, p_dummy = 0.0;
  model(n, &q_scale, &p_dummy);
  double totalizer_t = 0.0;
  std::uint8_t page = 0;
  std::string& log = out.candump;
  auto emit = [&](CanFrame& f) {
    log += format_candump_line(f, "can0");
    log += '\n';
    ++out.frames;
  };
  for (long long t = 0; t <= end_us; t += tick_us) {
    const double ts = static_cast<double>(t) * 1e-6;
    std::size_t step = static_cast<std::size_t>(ts / spec.step_s);
    if (step >= spec.steps_rpm.size()) step = spec.steps_rpm.size() - 1;
    const double n_cmd = spec.steps_rpm[step];
    const double dt = static_cast<double>(tick_us) * 1e-6;
    n += (n_cmd - n) * (1.0 - std::exp(-dt / spec.drive_lag_s));
    speed_history.push_back(n);
    const long long lag_ticks = std::llround(spec.tau_s * 1e6 / static_cast<double>(tick_us));
    const double n_lagged = speed_history[static_cast<std::size_t>(
        std::max<long long>(0, static_cast<long long>(speed_history.size()) - 1 - lag_ticks))];
    double q_m = 0.0, p_m = 0.0;
    model(n_lagged, &q_m, &p_m);
    q_scale += (q_m - q_scale) * (1.0 - std::exp(-dt / spec.T_s));
    totalizer_t += q_scale * dt / 3600.0;

    const double abs_s = static_cast<double>(start_us + t) * 1e-6;
    if (t % drive_us == 0) {
      double q_now = 0.0, p_now = 0.0;
      model(n, &q_now, &p_now);
      const double p_meas = p_now / spec.eta + spec.P0_kW + spec.noise_P_kW * noise.normal();
      const double n_meas = n + 0.05 * noise.normal();
      CanFrame f;
      f.ts_s = abs_s;
      f.id = kDriveId;
      f.len = 8;
      put(drive, "MotorSpeed", n_meas, &f);
      put(drive, "Power", p_meas, &f);
      put(drive, "Torque", kW_to_W(p_meas) / std::max(rpm_to_rad_s(n_meas), 1e-3), &f);
      put(drive, "DriveState", 1, &f);
      emit(f);
    }
    if (t % scale_us == 0) {
      CanFrame f;
      f.ts_s = abs_s;
      f.id = kScaleId;
      f.flags = kFrameExtended;
      f.len = 8;
      put(scale, "Flow", q_scale + spec.noise_Q_tph * noise.normal(), &f);
      put(scale, "Totalizer", totalizer_t, &f);
      emit(f);
    }
    if (t % hopper_us == 0) {
      CanFrame f;
      f.ts_s = abs_s;
      f.id = kHopperId;
      f.len = 8;
      put(hopper, "Page", page, &f);
      if (page == 0) {
        put(hopper, "Level", 100.0 * (0.6 + 0.15 * std::sin(2.0 * kPi * ts / 120.0)), &f);
      } else {
        put(hopper, "Hours", 1234.0 + ts / 3600.0, &f);
      }
      page = static_cast<std::uint8_t>(page ^ 1u);
      emit(f);
    }
    // A short disturbance on the bus: error-warning, then back to error-active.
    if (t == std::llround(0.52 * static_cast<double>(end_us)) / tick_us * tick_us ||
        t == (std::llround(0.52 * static_cast<double>(end_us)) / tick_us + 100) * tick_us) {
      const bool warning = t == std::llround(0.52 * static_cast<double>(end_us)) / tick_us * tick_us;
      CanFrame f;
      f.ts_s = abs_s + 0.001;
      f.flags = kFrameError;
      f.id = CAN_ERR_CRTL | CAN_ERR_CNT;
      f.len = 8;
      f.data[1] = warning ? CAN_ERR_CRTL_RX_WARNING : CAN_ERR_CRTL_ACTIVE;
      f.data[7] = warning ? 97 : 40;
      emit(f);
    }
  }
  return out;
}

namespace {

// The bytes of a file, or nullopt when it cannot be read (absent).
bool read_whole(const std::string& path, std::string* out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::ostringstream text;
  text << f.rdbuf();
  *out = text.str();
  return true;
}

}  // namespace

SampleFiles write_sample(const std::string& folder, const std::string& table_path, const SampleSpec& spec,
                         bool force) {
  const std::string dir = folder.empty() ? std::string(".") : folder;
  Table table;
  std::string plant_table;
  if (table_path.empty()) {
    table = make_sample_table(spec);
    plant_table = "sample_table.augtab";
  } else {
    table = load_table(table_path);
    // The plant file names the table relative to its own folder.
    std::error_code ec;
    const auto rel = std::filesystem::relative(std::filesystem::absolute(table_path),
                                               std::filesystem::absolute(dir), ec);
    plant_table = ec || rel.empty() ? std::filesystem::absolute(table_path).string() : rel.string();
  }
  const std::vector<std::uint8_t> blob = encode_augtab(table);
  TableView view;
  Status s = view.open(blob.data(), blob.size());
  Estimator est;
  if (s == Status::kOk) s = est.open(&view);
  if (s != Status::kOk) throw std::runtime_error("sample: table: " + std::string(status_message(s)));
  SampleFiles files = make_sample(est, spec, plant_table);
  // An existing file that differs from what would be written (an edited plant file, say) is
  // not overwritten unless asked: the same sample again is harmless.
  std::vector<std::pair<std::string, std::string>> outputs = {
      {"conveyor.dbc", files.dbc}, {"plant.toml", files.plant_toml}, {"conveyor.log", files.candump}};
  if (table_path.empty()) outputs.emplace_back("sample_table.augtab", std::string(blob.begin(), blob.end()));
  if (!force) {
    for (const auto& [name, text] : outputs) {
      std::string old;
      const std::string path = dir + "/" + name;
      if (read_whole(path, &old) && old != text) {
        throw std::runtime_error(path + ": exists and differs from the sample; not overwritten "
                                 "(another --out, or --force to overwrite)");
      }
    }
  }
  if (table_path.empty()) save_table(table, dir + "/sample_table.augtab");
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
    f << text;
    f.close();
    if (!f) throw std::runtime_error(path + ": write error");
  };
  write("conveyor.dbc", files.dbc);
  write("plant.toml", files.plant_toml);
  write("conveyor.log", files.candump);
  return files;
}

}  // namespace auger::logger
