// The pipeline the replay and the live logger share (replay.hpp): the plant loaded, frames into
// the store and the monitor, skipping what a database already holds, the paced replay, summary.
#include "auger/logger/plant/replay.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "auger/estimator/table.hpp"
#include "auger/logger/store/store_schema.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"

namespace auger::logger {

namespace {

}  // namespace

std::string cell(double v, int width, int precision) {
  char buf[64];
  if (std::isfinite(v)) {
    std::snprintf(buf, sizeof buf, "%*.*f", width, precision, v);
  } else {
    std::snprintf(buf, sizeof buf, "%*s", width, "-");
  }
  return buf;
}

PlantRuntime::PlantRuntime(const PlantConfig& plant) : plant_(plant) {
  if (plant_.dbc_path.empty()) throw PlantError(plant_.path + ": dbc: missing (the DBC file)");
  dbc_ = load_dbc(plant_.dbc_path);
  const Table table = load_table(plant_.table_path);
  blob_ = encode_augtab(table);
  Status s = view_.open(blob_.data(), blob_.size());
  if (s != Status::kOk) throw PlantError(plant_.table_path + ": " + status_message(s));
  s = estimator_.open(&view_);
  if (s != Status::kOk) throw PlantError(plant_.table_path + ": " + status_message(s));
  monitor_ = std::make_unique<Monitor>(plant_, dbc_, estimator_);
}

void PlantRuntime::write_plant_keys(Store* store) const {
  store->set_plant("name", plant_.name);
  // Plant values with 15 digits: 11.3, not 11.300000000000002.
  store->set_plant(schema::plant::kOuterDiameter, format_significant(m_to_mm(plant_.outer_diameter_m), 15));
  store->set_plant(schema::plant::kShaftDiameter, format_significant(m_to_mm(plant_.shaft_diameter_m), 15));
  store->set_plant(schema::plant::kPitch, format_significant(m_to_mm(plant_.pitch_m), 15));
  store->set_plant("L_m", format_significant(plant_.length_m, 15));
  store->set_plant(schema::plant::kModelTable, plant_.table_path);
  store->set_plant("dbc", plant_.dbc_path);
  store->set_plant("plant_file", plant_.path);
  store->set_plant("required_flow_tph", format_significant(kg_s_to_tph(plant_.required_flow_kg_s), 15));
  store->set_plant("min_speed_rpm", format_significant(rad_s_to_rpm(plant_.min_speed_rad_s), 15));
  store->set_plant("max_speed_rpm", format_significant(rad_s_to_rpm(plant_.max_speed_rad_s), 15));
  store->set_plant("flow_delay_s", format_significant(plant_.flow_delay_s, 15));
  store->set_plant("sample_period_s", format_significant(plant_.sample_period_s, 15));
  store->set_plant(schema::plant::kFlowBand, format_significant(kg_s_to_tph(plant_.flow_band_kg_s), 15));
  store->set_plant(schema::plant::kPowerBand, format_significant(plant_.power_band_W / 1000.0, 15));
}

Pipeline::Pipeline(Store* store, PlantRuntime* plant, const PipelineOptions& options)
    : store_(store), plant_(plant), options_(options) {}

void Pipeline::event(double t_s, const std::string& kind, const std::string& detail) {
  store_->add_event(t_s, kind, detail);
  ++counters_.events;
  if (options_.out != nullptr) {
    *options_.out << "event " << cell(have_origin_ ? t_s - origin_s_ : 0.0, 8, 1) << " s  " << kind
                  << ": " << detail << "\n";
  }
}

void Pipeline::print_sample(const Sample& s) {
  std::ostream& o = *options_.out;
  if (!header_printed_) {
    header_printed_ = true;
    o << "     t_s   n_rpm   Q_tph  Q_pred  Q_res    P_kW  P_pred  P_res  n_sugg\n";
  }
  o << cell(s.t_s - origin_s_, 8, 1) << cell(s.n_rpm, 8, 1) << cell(s.Q_tph, 8, 3)
    << cell(s.Q_pred_tph, 8, 3) << cell(s.Q_resid_tph, 7, 3) << cell(s.P_kW, 8, 3)
    << cell(s.P_pred_kW, 8, 3) << cell(s.P_resid_kW, 7, 3) << cell(s.n_suggested_rpm, 8, 1) << "\n";
}

bool Pipeline::already_stored(const CanFrame& frame) const {
  if (resume_.empty() || !(frame.ts_s <= resume_.last_frame_s)) return false;
  return frame.ts_s < resume_.last_frame_s || seen_at_last_ < resume_.frames_at_last;
}

void Pipeline::resume_after(const StoredEnd& end) {
  resume_ = end;
  seen_at_last_ = 0;
}

void Pipeline::on_frame(const CanFrame& frame) {
  const bool skip = already_stored(frame);
  if (skip && frame.ts_s == resume_.last_frame_s) ++seen_at_last_;
  if (!have_origin_) {
    have_origin_ = true;
    origin_s_ = frame.ts_s;
  }
  if (skip) {
    ++counters_.skipped;
  } else {
    if (!start_recorded_) {
      start_recorded_ = true;
      if (!start_kind_.empty()) event(frame.ts_s, start_kind_, start_detail_);
    }
    ++counters_.frames;
    store_->add_frame(frame);
    Event bus_event;
    if (bus_.on_frame(frame, &bus_event)) {
      ++counters_.error_frames;
      event(bus_event.t_s, bus_event.kind, bus_event.detail);
    }
  }
  if (plant_ != nullptr) {
    samples_.clear();
    events_.clear();
    Monitor& m = plant_->monitor();
    m.on_frame(frame, &samples_, &events_);
    // Resumed: the samples and events up to the stored ones are there already.
    const double sample_floor = resume_.empty() ? -1e300 : resume_.last_sample_s;
    const double event_floor = resume_.empty() ? -1e300 : resume_.last_event_s;
    for (const Sample& s : samples_) {
      if (s.t_s <= sample_floor) continue;
      store_->add_sample(s);
      ++counters_.samples;
      if (options_.out != nullptr) {
        const auto slot = static_cast<long long>(std::floor((s.t_s - origin_s_) / options_.print_period_s + 1e-6));
        if (slot != last_print_slot_) {
          last_print_slot_ = slot;
          print_sample(s);
        }
      }
      if (options_.send_suggestion && s.t_s - last_send_s_ >= plant_->plant().suggestion_period_s &&
          m.suggestion_status() == Status::kOk) {
        CanFrame out;
        if (m.suggestion_frame(s.t_s, &out)) {
          last_send_s_ = s.t_s;
          store_->add_frame(out);
          if (options_.send) options_.send(out);
          ++counters_.sent;
        }
      }
    }
    for (const Event& e : events_) {
      if (skip && e.t_s <= event_floor) continue;
      event(e.t_s, e.kind, e.detail);
    }
  }
  store_->commit_if_due();
}

void Pipeline::flush() { store_->commit(); }

void Pipeline::set_start_event(const std::string& kind, const std::string& detail) {
  start_kind_ = kind;
  start_detail_ = detail;
}

SourceStats read_frames(const std::string& path, const std::function<void(const CanFrame&)>& sink) {
  const std::unique_ptr<FrameReader> reader = open_log(path);
  CanFrame frame;
  while (reader->next(&frame)) sink(frame);
  return reader->stats();
}

namespace {
struct Stopped {};  // thrown out of the frame source when ReplayOptions::stop is set
}  // namespace

ReplaySummary replay_file(const std::string& path, Store* store, PlantRuntime* plant,
                          const ReplayOptions& options) {
  ReplaySummary summary;
  summary.source = path;
  summary.have_plant = plant != nullptr;
  Pipeline pipeline(store, plant, options.pipeline);
  const StoredEnd end = store->stored_end();
  if (!end.empty()) {
    if (!options.resume) {
      throw StoreError(store->path() + ": holds " + std::to_string(end.frames) +
                       " frames already; a replay into it would store them twice");
    }
    summary.resumed = true;
    summary.resumed_after_s = end.last_frame_s;
    pipeline.resume_after(end);
  }
  auto stopping = [&] { return options.stop != nullptr && options.stop->load(); };
  const auto now = [&] { return options.now ? options.now() : std::chrono::steady_clock::now(); };
  const auto wall_start = now();
  // Realtime pacing on a virtual clock that advances by the frames' steps, each at most
  // kMaxRealtimePause_s (of wall time) and never backwards: a leap of the time stamps costs
  // one short pause, not the leap, and a step back does not speed up what follows.
  double virtual_s = 0.0, prev_ts = 0.0;
  bool have_prev = false;
  const double rate = options.rate > 0 ? options.rate : 1.0;
  auto feed = [&](const CanFrame& f) {
    if (stopping()) throw Stopped{};
    if (options.realtime && !pipeline.already_stored(f) && std::isfinite(f.ts_s)) {
      if (have_prev) {
        const double step = (f.ts_s - prev_ts) / rate;
        virtual_s += std::min(std::max(step, 0.0), kMaxRealtimePause_s);
      }
      have_prev = true;
      prev_ts = f.ts_s;
      const auto target = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                           std::chrono::duration<double>(virtual_s));
      // Sleep in slices: commit what is pending (at least every commit interval) and see a stop.
      while (now() < target) {
        if (stopping()) throw Stopped{};
        store->commit_if_due();
        const auto until = std::min(target, now() + std::chrono::milliseconds(100));
        if (options.sleep_until)
          options.sleep_until(until);
        else
          std::this_thread::sleep_until(until);
      }
    }
    pipeline.on_frame(f);
  };
  pipeline.set_start_event("config", "replay of " + path + (plant ? " with plant " + plant->plant().path : "") +
                                         (summary.resumed ? " (resumed after the stored frames)" : ""));
  if (plant != nullptr) plant->write_plant_keys(store);
  double last_ts = 0.0;
  SourceStats st;
  try {
    st = read_frames(path, [&](const CanFrame& f) {
      last_ts = f.ts_s;
      feed(f);
    });
  } catch (const Stopped&) {
    summary.interrupted = true;
    pipeline.event(last_ts, "stop", "replay interrupted after " + std::to_string(pipeline.counters().frames) +
                                        " frames");
  }
  summary.bad_lines = st.bad_lines;
  summary.duplicates = st.duplicates;
  summary.backward = st.backward;
  summary.issues = st.issues;
  summary.byte_offsets = st.byte_offsets;
  summary.bad_rows = st.bad_rows;
  if ((st.bad_lines > 0 || st.duplicates > 0 || st.backward > 0 || st.bad_rows > 0) && pipeline.counters().frames > 0) {
    pipeline.event(last_ts, "log_issues",
                   std::to_string(st.bad_lines) + " bad lines, " + std::to_string(st.duplicates) +
                       " duplicates, " + std::to_string(st.backward) + " backward time stamps, " +
                       std::to_string(st.bad_rows) + " unreadable rows in " + path);
  }
  pipeline.flush();
  summary.frames = pipeline.counters().frames;
  summary.pipeline = pipeline.counters();
  if (plant != nullptr) {
    summary.monitor = plant->monitor().counters();
    summary.suggestion = plant->monitor().suggestion();
    summary.suggestion_status = plant->monitor().suggestion_status();
  }
  summary.wall_s = std::chrono::duration<double>(now() - wall_start).count();
  return summary;
}

void print_replay_summary(const ReplaySummary& s, std::ostream& out) {
  out << "replayed " << s.frames << " frames from " << s.source << " in " << cell(s.wall_s, 0, 3)
      << " s";
  if (s.wall_s > 0) out << " (" << cell(static_cast<double>(s.frames) / s.wall_s, 0, 0) << " frames/s)";
  out << "\n";
  if (s.interrupted) out << "  interrupted: what was read is committed\n";
  if (s.resumed) {
    out << "  the database held frames up to t = " << format_significant(s.resumed_after_s, 15)
        << " s: " << s.pipeline.skipped << " frames of the log were there already and were not stored again\n";
  }
  out << (s.byte_offsets ? "  bad objects " : "  bad lines ") << s.bad_lines << ", duplicates " << s.duplicates << ", backward time stamps "
      << s.backward << ", error frames " << s.pipeline.error_frames;
  if (s.bad_rows > 0) out << ", unreadable rows " << s.bad_rows;
  out << "\n";
  const std::size_t shown = s.issues.size() < 10 ? s.issues.size() : 10;
  for (std::size_t i = 0; i < shown; ++i) {
    out << (s.byte_offsets ? "  byte " : "  line ") << s.issues[i].line << ": " << s.issues[i].reason << "\n";
  }
  if (s.issues.size() > shown) out << "  ... (" << s.issues.size() - shown << " more issues listed)\n";
  if (!s.have_plant) return;
  out << "  decoded frames " << s.monitor.decoded_frames << ", unknown ids " << s.monitor.unknown_ids
      << ", wrong length " << s.monitor.wrong_length << ", cut-off signals " << s.monitor.cut_off_signals
      << ", bad values " << s.monitor.bad_values;
  if (s.monitor.time_outliers > 0) out << ", time stamps far ahead (left out) " << s.monitor.time_outliers;
  out << "\n";
  out << "  samples " << s.pipeline.samples << ", events " << s.pipeline.events;
  if (s.pipeline.sent > 0) out << ", suggestion frames sent " << s.pipeline.sent;
  out << "\n";
  const SpeedSuggestion& g = s.suggestion;
  if (s.pipeline.samples == 0) {
    out << "suggested speed: none (no samples were made from this log)\n";
  } else if (s.suggestion_status == Status::kOk) {
    out << "suggested speed: " << cell(rad_s_to_rpm(g.speed_rad_s), 0, 1) << " rpm (Q "
        << cell(kg_s_to_tph(g.flow_kg_s), 0, 3) << " t/h, P " << cell(W_to_kW(g.power_W), 0, 3)
        << " kW, " << cell(J_per_kg_to_kWh_per_t(g.specific_energy_J_per_kg), 0, 4) << " kWh/t)\n";
  } else if (s.suggestion_status == Status::kUnreachable) {
    out << "suggested speed: none, the required flow is unreachable; at most "
        << cell(kg_s_to_tph(g.max_flow_kg_s), 0, 3) << " t/h at "
        << cell(rad_s_to_rpm(g.max_flow_speed_rad_s), 0, 1) << " rpm\n";
  } else {
    out << "suggested speed: none (" << status_message(s.suggestion_status) << ")\n";
  }
}

}  // namespace auger::logger
