#pragma once
/// Replay of recorded CAN traffic (any format of log_formats.hpp) through the same
/// pipeline as the live logger: raw frames to the store, error frames to bus events, and with a
/// plant file the monitor's samples, residual events and suggested speed.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "auger/estimator/estimator.hpp"
#include "auger/estimator/suggest.hpp"
#include "auger/estimator/table_view.hpp"
#include "auger/logger/can/candump.hpp"
#include "auger/logger/can/dbc.hpp"
#include "auger/logger/can/frame.hpp"
#include "auger/logger/can/log_formats.hpp"
#include "auger/logger/plant/monitor.hpp"
#include "auger/logger/plant/plant.hpp"
#include "auger/logger/store/store.hpp"

namespace auger::logger {

/// A plant file with what it points at, loaded: the DBC, the table (or extended model) and its
/// estimator, and the monitor. Throws PlantError / DbcError / TableError naming the file.
class PlantRuntime {
 public:
  explicit PlantRuntime(const PlantConfig& plant);
  PlantRuntime(const PlantRuntime&) = delete;
  PlantRuntime& operator=(const PlantRuntime&) = delete;

  const PlantConfig& plant() const { return plant_; }
  const DbcDatabase& dbc() const { return dbc_; }
  const Estimator& estimator() const { return estimator_; }
  Monitor& monitor() { return *monitor_; }
  /// Writes the plant keys (D_mm, d_mm, s_mm, L_m, table, dbc, required_flow_tph, ...).
  void write_plant_keys(Store* store) const;

 private:
  PlantConfig plant_;
  DbcDatabase dbc_;
  std::vector<std::uint8_t> blob_;
  TableView view_;
  Estimator estimator_;
  std::unique_ptr<Monitor> monitor_;
};

struct PipelineOptions {
  std::ostream* out = nullptr;   ///< measured vs predicted lines and events; nullptr: quiet
  double print_period_s = 5.0;   ///< frame time between printed sample lines
  bool send_suggestion = false;  ///< publish the suggested speed as a frame (off by default)
  /// Called with each suggestion frame (the live logger writes it to the bus); the frame is
  /// also stored in messages.
  std::function<void(const CanFrame&)> send;
};

struct PipelineCounters {
  std::size_t frames = 0;
  std::size_t skipped = 0;  ///< frames already in the database (a resumed replay), not stored again
  std::size_t error_frames = 0;
  std::size_t samples = 0;
  std::size_t events = 0;
  std::size_t sent = 0;
};

/// Frames in, rows out: the part the replay and the live logger share.
class Pipeline {
 public:
  /// `store` and `plant` (nullable: raw frames and bus events only) must outlive the pipeline.
  Pipeline(Store* store, PlantRuntime* plant, const PipelineOptions& options);
  void on_frame(const CanFrame& frame);
  /// Records an event (and prints it).
  void event(double t_s, const std::string& kind, const std::string& detail);
  /// Commits everything.
  void flush();
  /// An event recorded at the time of the first frame (e.g. the configuration of a replay).
  void set_start_event(const std::string& kind, const std::string& detail);
  /// Resumes after what a database already holds: frames up to `end` (by time stamp, and by
  /// count at the last time stamp) still feed the monitor, so that its state is as in one
  /// replay, but neither they nor their samples and events are stored again.
  void resume_after(const StoredEnd& end);
  /// True when `frame` is one that resume_after() leaves out (does not count it).
  bool already_stored(const CanFrame& frame) const;
  const PipelineCounters& counters() const { return counters_; }

 private:
  void print_sample(const Sample& s);

  Store* store_;
  PlantRuntime* plant_;
  PipelineOptions options_;
  BusWatcher bus_;
  std::vector<Sample> samples_;
  std::vector<Event> events_;
  double origin_s_ = 0.0;
  bool have_origin_ = false;
  double last_send_s_ = -1e300;
  bool header_printed_ = false;
  long long last_print_slot_ = -1;
  std::string start_kind_, start_detail_;
  bool start_recorded_ = false;
  StoredEnd resume_;
  std::uint64_t seen_at_last_ = 0;
  PipelineCounters counters_;
};

/// Calls `sink` with every frame of a log in any format of log_formats() (told apart by the
/// file's first bytes), in file order. Throws on I/O errors; bad lines are counted.
SourceStats read_frames(const std::string& path, const std::function<void(const CanFrame&)>& sink);

/// The longest wait between two frames of a --realtime replay (s of wall time): a forward leap
/// of the time stamps (a gap in the record, or a wrong clock) is shortened to this.
constexpr double kMaxRealtimePause_s = 5.0;

struct ReplayOptions {
  bool realtime = false;  ///< pace the frames by their time stamps
  double rate = 1.0;      ///< with realtime: 2 = twice as fast
  /// Set (e.g. by a SIGINT/SIGTERM handler) to stop the replay: what was read is committed and
  /// summarised (ReplaySummary::interrupted). Polled at every frame and while pacing.
  const std::atomic<bool>* stop = nullptr;
  /// Into a database that holds frames already: resume after its last time stamp (true), or
  /// refuse (false: StoreError).
  bool resume = true;
  PipelineOptions pipeline;
  /// The clock that realtime pacing reads and waits on; empty: std::chrono::steady_clock and
  /// std::this_thread::sleep_until. A test seam: a test injects a clock it advances itself.
  std::function<std::chrono::steady_clock::time_point()> now;
  std::function<void(std::chrono::steady_clock::time_point)> sleep_until;
};

struct ReplaySummary {
  std::string source;
  std::size_t frames = 0;
  std::size_t bad_lines = 0;
  std::size_t duplicates = 0;
  std::size_t backward = 0;
  std::vector<LineIssue> issues;  ///< the first bad lines, duplicates, backward steps
  bool byte_offsets = false;      ///< issues are placed by byte offset (binary logs), not line
  std::size_t bad_rows = 0;       ///< python-can database rows that could not be read
  PipelineCounters pipeline;
  MonitorCounters monitor;
  bool have_plant = false;
  SpeedSuggestion suggestion;
  Status suggestion_status = Status::kBadArgument;
  double wall_s = 0.0;
  bool interrupted = false;     ///< stopped by ReplayOptions::stop
  bool resumed = false;         ///< the database held frames; those were not stored again
  double resumed_after_s = kNaN;
};

/// Replays a log of any format of log_formats() (told apart by the file's first bytes) into
/// `store`. `plant` may be null. Throws on I/O errors; bad lines are counted, not thrown.
ReplaySummary replay_file(const std::string& path, Store* store, PlantRuntime* plant,
                          const ReplayOptions& options);

/// Writes a readable summary (counts, first issues with line numbers, suggestion).
void print_replay_summary(const ReplaySummary& summary, std::ostream& out);

/// `v` right-aligned in `width` characters with `precision` decimals, or "-" when it is not
/// finite (a sample without a prediction yet): the columns of replay and status output.
std::string cell(double v, int width, int precision);

}  // namespace auger::logger
