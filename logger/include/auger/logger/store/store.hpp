#pragma once
/// The logger's SQLite database (the contract in the logger issue and docs/logger.md):
///   messages  raw frames in python-can's SqliteWriter schema, so python-can reads our logs
///   samples   decoded, time-aligned samples with predictions, residuals and suggested speed
///   events    bus errors and states, restarts, configuration, residual band alarms
///   plant     key/value: geometry (D_mm, d_mm, s_mm, L_m), table, ...
///   PRAGMA user_version = 1
/// WAL journal, one transaction per batch (committed at least every `commit_interval_s` of
/// wall time, so at most that much data is at risk), prepared statements only, retention by age
/// or size. Configuration and I/O errors (a read-only file, a full disk) are StoreError with the
/// path; what was committed before stays intact.
#include <cstddef>
#include <cstdint>
#include <chrono>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "auger/logger/can/frame.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace auger::logger {

class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr int kStoreSchemaVersion = 1;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One row of the samples table. Units as named (the contract's edge units); NaN is NULL.
struct Sample {
  double t_s = 0.0;
  double n_rpm = kNaN;
  double P_kW = kNaN;
  double Q_tph = kNaN;
  double hopper_level = kNaN;
  double hours = kNaN;
  double Q_pred_tph = kNaN;
  double P_pred_kW = kNaN;
  double Q_resid_tph = kNaN;
  double P_resid_kW = kNaN;
  double n_suggested_rpm = kNaN;
};

struct Event {
  double t_s = 0.0;
  std::string kind;    ///< e.g. "bus_error", "bus_off", "restart", "config", "Q_out_of_band"
  std::string detail;  ///< one readable sentence
};

struct StoreOptions {
  double commit_interval_s = 1.0;    ///< wall time between commits: the most data at risk
  std::size_t commit_rows = 500000;  ///< commit also after this many rows (bounds the WAL)
  double retention_age_s = 0.0;      ///< >0: delete rows older than the newest time minus this
  std::int64_t retention_bytes = 0;  ///< >0: delete the oldest rows while the data is larger
  double retention_check_s = 60.0;   ///< wall time between retention passes (0: every commit)
  bool synchronous_full = true;      ///< fsync the WAL at every commit (power-loss safe)
};

/// Where the data already in a database ends (for a replay that resumes).
struct StoredEnd {
  std::uint64_t frames = 0;         ///< frames stored
  double last_frame_s = kNaN;       ///< the latest frame time stamp
  std::uint64_t frames_at_last = 0; ///< frames stored with exactly that time stamp
  double last_sample_s = kNaN;      ///< the latest sample time (NaN: none)
  double last_event_s = kNaN;       ///< the latest event time (NaN: none)
  bool empty() const { return frames == 0; }
};

struct StoreCounters {
  std::uint64_t frames_committed = 0;
  std::uint64_t samples_committed = 0;
  std::uint64_t events_committed = 0;
  std::uint64_t rows_pending = 0;  ///< added but not yet committed
  std::uint64_t commits = 0;
  std::uint64_t rows_deleted = 0;  ///< by retention
};

class Store {
 public:
  /// Opens or creates the database, switches to WAL and creates the schema (an existing
  /// python-can log gets the other tables added). Throws StoreError naming the path.
  explicit Store(const std::string& path, const StoreOptions& options = {});
  /// Commits what is pending; errors at this point are swallowed (call close() to see them).
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  /// Queues one raw frame in the open transaction. Throws StoreError on an I/O error.
  void add_frame(const CanFrame& frame);
  void add_sample(const Sample& sample);
  void add_event(double t_s, std::string_view kind, std::string_view detail);
  /// Sets one plant key (insert or replace), in the open transaction.
  void set_plant(std::string_view key, std::string_view value);

  /// Commits when the interval or the row limit is reached. True when it committed.
  bool commit_if_due();
  /// Commits the open transaction now (no-op without one) and runs retention when due.
  void commit();
  /// Commits and closes; throws StoreError when the last commit fails.
  void close();

  /// Deletes rows by age and size now (normally done by commit()).
  void apply_retention();

  /// Where the committed data ends (frames, samples, events). Throws StoreError.
  StoredEnd stored_end();

  const StoreCounters& counters() const { return counters_; }
  const std::string& path() const { return path_; }
  sqlite3* handle() { return db_; }

 private:
  void begin_if_needed();
  void finalize_statements();
  void exec(const char* sql);
  [[noreturn]] void fail(int rc, const std::string& what);
  void step_insert(sqlite3_stmt* stmt, const char* what, bool count_row);
  std::int64_t data_bytes();
  void flush_frames();

  static constexpr std::size_t kFrameBatch = 64;  ///< frames per INSERT statement

  std::string path_;
  StoreOptions options_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_frame_ = nullptr;
  sqlite3_stmt* insert_frames_ = nullptr;  // kFrameBatch rows
  sqlite3_stmt* insert_sample_ = nullptr;
  sqlite3_stmt* insert_event_ = nullptr;
  sqlite3_stmt* set_plant_ = nullptr;
  sqlite3_stmt* begin_ = nullptr;
  sqlite3_stmt* commit_ = nullptr;
  bool in_transaction_ = false;
  CanFrame frame_buffer_[kFrameBatch];
  std::size_t buffered_ = 0;
  std::uint64_t pending_frames_ = 0, pending_samples_ = 0, pending_events_ = 0;
  std::chrono::steady_clock::time_point transaction_start_{};
  std::chrono::steady_clock::time_point last_retention_{};
  double newest_t_s_ = -std::numeric_limits<double>::infinity();
  StoreCounters counters_;
};

/// Reads raw frames from a python-can SQLite log (or ours): the messages table in rowid order.
class MessagesReader {
 public:
  /// Opens read-only; throws StoreError naming the path when it is not such a database.
  explicit MessagesReader(const std::string& path);
  ~MessagesReader();
  MessagesReader(const MessagesReader&) = delete;
  MessagesReader& operator=(const MessagesReader&) = delete;
  /// Next frame; false at the end. Rows with a bad dlc or data are counted in bad_rows().
  bool next(CanFrame* out);
  std::size_t bad_rows() const { return bad_rows_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* select_ = nullptr;
  std::size_t bad_rows_ = 0;
};

/// True when the file starts with the SQLite header ("SQLite format 3").
bool is_sqlite_file(const std::string& path);

/// What `auger status` shows: counts, time span, the latest samples and events, residuals.
struct StoreSummary {
  std::vector<std::pair<std::string, std::string>> plant;
  std::uint64_t frames = 0, error_frames = 0, samples = 0, events = 0;
  double first_t_s = kNaN, last_t_s = kNaN;  ///< span of the frames
  std::vector<Sample> latest_samples;        ///< oldest first
  std::vector<Event> latest_events;          ///< oldest first
  double Q_resid_rms_tph = kNaN, P_resid_rms_kW = kNaN;  ///< over all samples
  double Q_resid_mean_tph = kNaN, P_resid_mean_kW = kNaN;
  int user_version = 0;
};

/// Reads a summary from a logger database (read-only). Throws StoreError.
StoreSummary summarize_store(const std::string& path, std::size_t latest_samples,
                             std::size_t latest_events);

/// Reads every sample in time order (for the diagnosis and tests). Throws StoreError.
std::vector<Sample> read_samples(const std::string& path);
/// Reads every event in rowid order. Throws StoreError.
std::vector<Event> read_events(const std::string& path);

}  // namespace auger::logger
