// The logger's SQLite database (store.hpp): opening with an integrity check, WAL and the schema
// version, batched inserts, commits, retention, and the read-only readers of what was stored.
#include "auger/logger/store/store.hpp"
#include "auger/logger/store/sqlite_read_only.hpp"
#include "auger/logger/store/store_schema.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>

namespace auger::logger {

// The tables and columns (store_schema.hpp).
namespace messages = schema::messages;
namespace samples = schema::samples;
namespace events = schema::events;
namespace plant = schema::plant;
using schema::all_columns;
using schema::column_at;
using schema::sql;

namespace {

// The position of a column in its table (a SELECT of all_columns), checked at compile time.
template <const schema::Column& C>
constexpr int sample_col() { return column_at<samples::kTable, C>(); }
template <const schema::Column& C>
constexpr int frame_col() { return column_at<messages::kTable, C>(); }
template <const schema::Column& C>
constexpr int event_col() { return column_at<events::kTable, C>(); }

// "INSERT INTO t VALUES (?1, ?2, ...)" over every column of the table.
std::string insert_sql(const schema::Table& t, const char* verb = "INSERT INTO ") {
  std::string out = sql(verb, t, " VALUES (");
  for (std::size_t i = 1; i <= t.count; ++i) out += (i > 1 ? ", ?" : "?") + std::to_string(i);
  return out + ")";
}

std::string rc_text(sqlite3* db, int rc) {
  std::string text = sqlite3_errstr(rc);
  if (db != nullptr) {
    const char* msg = sqlite3_errmsg(db);
    if (msg != nullptr && text != msg) text += std::string(" (") + msg + ")";
  }
  if ((rc & 0xFF) == SQLITE_FULL) text = "disk full: " + text;
  if ((rc & 0xFF) == SQLITE_READONLY) text = "read-only database: " + text;
  return text;
}

void bind_real_or_null(sqlite3_stmt* stmt, int index, double value) {
  if (std::isfinite(value)) {
    sqlite3_bind_double(stmt, index, value);
  } else {
    sqlite3_bind_null(stmt, index);
  }
}

double column_real(sqlite3_stmt* stmt, int index) {
  return sqlite3_column_type(stmt, index) == SQLITE_NULL ? kNaN : sqlite3_column_double(stmt, index);
}

std::string column_text(sqlite3_stmt* stmt, int index) {
  const unsigned char* t = sqlite3_column_text(stmt, index);
  return t == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(t));
}


// A read-only connection for the readers, closed by its destructor.
struct ReadOnlyDb {
  sqlite3* db = nullptr;
  std::string path;
  explicit ReadOnlyDb(const std::string& p) : path(p) {
    if (access(p.c_str(), R_OK) != 0) {
      throw StoreError(p + ": cannot read database: " + std::strerror(errno));
    }
    const int rc = open_sqlite_read_only(p, &db);
    if (rc != SQLITE_OK) {
      const std::string why = rc_text(db, rc);
      sqlite3_close(db);
      db = nullptr;
      throw StoreError(p + ": cannot open database: " + why);
    }
    sqlite3_busy_timeout(db, 2000);
  }
  ~ReadOnlyDb() { sqlite3_close(db); }
  ReadOnlyDb(const ReadOnlyDb&) = delete;
  ReadOnlyDb& operator=(const ReadOnlyDb&) = delete;

  sqlite3_stmt* prepare(const char* sql) {
    sqlite3_stmt* stmt = nullptr;
    const int rc = sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr);
    if (rc != SQLITE_OK) {
      throw StoreError(path + ": not a logger database (" + rc_text(db, rc) + ")");
    }
    return stmt;
  }
  sqlite3_stmt* prepare(const std::string& sql) { return prepare(sql.c_str()); }
  // Finalizes a statement stepped to its end: anything but SQLITE_DONE (a malformed file, an
  // I/O error) is an error, not a short answer.
  void finish(sqlite3_stmt* stmt, int rc) {
    sqlite3_finalize(stmt);
    if (rc != SQLITE_DONE) throw StoreError(path + ": " + rc_text(db, rc));
  }
  bool has_table(const schema::Table& table) {
    sqlite3_stmt* stmt = prepare("SELECT 1 FROM sqlite_master WHERE type='table' AND name=?1");
    sqlite3_bind_text(stmt, 1, table.name, -1, SQLITE_STATIC);
    const bool found = sqlite3_step(stmt) == SQLITE_ROW;
    sqlite3_finalize(stmt);
    return found;
  }
  double scalar(const std::string& sql) {
    sqlite3_stmt* stmt = prepare(sql);
    double v = kNaN;
    const int rc = sqlite3_step(stmt);
    if (rc == SQLITE_ROW) {
      v = column_real(stmt, 0);
    } else if (rc != SQLITE_DONE) {
      sqlite3_finalize(stmt);
      throw StoreError(path + ": " + rc_text(db, rc));
    }
    sqlite3_finalize(stmt);
    return v;
  }
};

}  // namespace

Store::Store(const std::string& path, const StoreOptions& options) : path_(path), options_(options) {
  if (access(path.c_str(), F_OK) == 0 && access(path.c_str(), W_OK) != 0) {
    throw StoreError(path + ": database file is read-only (" + std::strerror(errno) +
                     "); nothing was written");
  }
  const bool existed = access(path.c_str(), F_OK) == 0;
  int rc = sqlite3_open_v2(path.c_str(), &db_,
                           SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string why = rc_text(db_, rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError(path + ": cannot open database: " + why);
  }
  try {
    if (sqlite3_db_readonly(db_, "main") == 1) {
      throw StoreError(path + ": database opened read-only; nothing was written");
    }
    sqlite3_extended_result_codes(db_, 1);
    sqlite3_busy_timeout(db_, 5000);
    // Rows appended to a damaged file could not be read back with the rest: refuse it before
    // anything is written (a read of every page, once per opening).
    if (existed) {
      sqlite3_stmt* check = nullptr;
      rc = sqlite3_prepare_v2(db_, "PRAGMA quick_check(1)", -1, &check, nullptr);
      if (rc != SQLITE_OK) fail(rc, "cannot check the database");
      rc = sqlite3_step(check);
      const std::string verdict = rc == SQLITE_ROW ? column_text(check, 0) : rc_text(db_, rc);
      sqlite3_finalize(check);
      if (verdict != "ok") throw StoreError(path + ": the database is damaged (" + verdict + "); nothing was written");
    }
    // A 64 MiB page cache: a second of frames stays in memory until its commit.
    exec("PRAGMA cache_size=-65536");
    // journal_mode returns the mode it set: anything but "wal" is an error.
    sqlite3_stmt* stmt = nullptr;
    rc = sqlite3_prepare_v2(db_, "PRAGMA journal_mode=WAL", -1, &stmt, nullptr);
    if (rc != SQLITE_OK) fail(rc, "cannot read the journal mode");
    rc = sqlite3_step(stmt);
    const std::string mode = rc == SQLITE_ROW ? column_text(stmt, 0) : std::string();
    sqlite3_finalize(stmt);
    if (rc != SQLITE_ROW) fail(rc, "cannot switch to WAL");
    if (mode != "wal") throw StoreError(path + ": cannot switch to WAL (journal mode is '" + mode + "')");
    exec(options_.synchronous_full ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL");
    // The schema version: 0 is a new file or a python-can log; anything else must be ours.
    rc = sqlite3_prepare_v2(db_, "PRAGMA user_version", -1, &stmt, nullptr);
    if (rc != SQLITE_OK) fail(rc, "cannot read the schema version");
    rc = sqlite3_step(stmt);
    const int version = rc == SQLITE_ROW ? sqlite3_column_int(stmt, 0) : -1;
    sqlite3_finalize(stmt);
    if (version < 0) fail(rc, "cannot read the schema version");
    if (version != 0 && version != kStoreSchemaVersion) {
      throw StoreError(path + ": schema version " + std::to_string(version) +
                       ", this logger writes version " + std::to_string(kStoreSchemaVersion));
    }
    exec("BEGIN IMMEDIATE");
    exec(schema::create_all().c_str());
    exec(("PRAGMA user_version=" + std::to_string(kStoreSchemaVersion)).c_str());
    exec("COMMIT");
    auto prepare = [this](const std::string& sql, sqlite3_stmt** out) {
      const int r = sqlite3_prepare_v3(db_, sql.c_str(), -1, SQLITE_PREPARE_PERSISTENT, out, nullptr);
      if (r != SQLITE_OK) fail(r, "cannot prepare " + sql);
    };
    prepare(insert_sql(messages::kTable), &insert_frame_);
    // Frames go in kFrameBatch rows per statement: a fraction of the per-statement cost each.
    std::string row = "(?";
    for (std::size_t c = 1; c < messages::kTable.count; ++c) row += ",?";
    row += ")";
    std::string batch_sql = sql("INSERT INTO ", messages::kTable, " VALUES ");
    for (std::size_t r = 0; r < kFrameBatch; ++r) batch_sql += (r == 0 ? "" : ",") + row;
    prepare(batch_sql, &insert_frames_);
    prepare(insert_sql(samples::kTable), &insert_sample_);
    prepare(insert_sql(events::kTable), &insert_event_);
    prepare(insert_sql(plant::kTable, "INSERT OR REPLACE INTO "), &set_plant_);
    prepare("BEGIN", &begin_);
    prepare("COMMIT", &commit_);
  } catch (...) {
    finalize_statements();
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
  last_retention_ = std::chrono::steady_clock::now();
}

Store::~Store() {
  if (db_ == nullptr) return;
  try {
    commit();
  } catch (const StoreError&) {
    // Reported by close(); a destructor must not throw.
  }
  if (in_transaction_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  finalize_statements();
  sqlite3_close(db_);
}

void Store::close() {
  if (db_ == nullptr) return;
  commit();
  finalize_statements();
  const int rc = sqlite3_close(db_);
  db_ = nullptr;
  if (rc != SQLITE_OK) throw StoreError(path_ + ": cannot close database: " + sqlite3_errstr(rc));
}

void Store::finalize_statements() {
  for (sqlite3_stmt** stmt : {&insert_frame_, &insert_frames_, &insert_sample_, &insert_event_, &set_plant_, &begin_, &commit_}) {
    sqlite3_finalize(*stmt);
    *stmt = nullptr;
  }
}

StoredEnd Store::stored_end() {
  commit();
  auto query = [this](const std::string& sql, double* a, double* b) {
    sqlite3_stmt* stmt = nullptr;
    int rc = sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr);
    if (rc != SQLITE_OK) fail(rc, "cannot read where the data ends (" + sql + ")");
    rc = sqlite3_step(stmt);
    if (rc == SQLITE_ROW) {
      *a = column_real(stmt, 0);
      if (b != nullptr) *b = column_real(stmt, 1);
    }
    sqlite3_finalize(stmt);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) fail(rc, "cannot read where the data ends");
  };
  StoredEnd e;
  double n = 0.0, last = kNaN;
  query(sql("SELECT COUNT(*), MAX(", messages::kTs, ") FROM ", messages::kTable), &n, &last);
  e.frames = static_cast<std::uint64_t>(n);
  e.last_frame_s = last;
  if (e.frames > 0 && std::isfinite(last)) {
    sqlite3_stmt* stmt = nullptr;
    const std::string at_last = sql("SELECT COUNT(*) FROM ", messages::kTable, " WHERE ", messages::kTs, " = ?1");
    int rc = sqlite3_prepare_v2(db_, at_last.c_str(), -1, &stmt, nullptr);
    if (rc != SQLITE_OK) fail(rc, "cannot read where the data ends");
    sqlite3_bind_double(stmt, 1, last);
    rc = sqlite3_step(stmt);
    if (rc == SQLITE_ROW) e.frames_at_last = static_cast<std::uint64_t>(sqlite3_column_int64(stmt, 0));
    sqlite3_finalize(stmt);
  }
  query(sql("SELECT MAX(", samples::kT, ") FROM ", samples::kTable), &e.last_sample_s, nullptr);
  query(sql("SELECT MAX(", events::kT, ") FROM ", events::kTable), &e.last_event_s, nullptr);
  return e;
}

void Store::fail(int rc, const std::string& what) {
  throw StoreError(path_ + ": " + what + ": " + rc_text(db_, rc));
}

void Store::exec(const char* sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    std::string msg = err != nullptr ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    if ((rc & 0xFF) == SQLITE_FULL) msg = "disk full: " + msg;
    throw StoreError(path_ + ": " + sql + ": " + msg);
  }
}

void Store::begin_if_needed() {
  if (in_transaction_) return;
  if (db_ == nullptr) throw StoreError(path_ + ": database is closed");
  const int rc = sqlite3_step(begin_);
  sqlite3_reset(begin_);
  if (rc != SQLITE_DONE) fail(rc, "cannot begin a transaction");
  in_transaction_ = true;
  transaction_start_ = std::chrono::steady_clock::now();
}

void Store::step_insert(sqlite3_stmt* stmt, const char* what, bool count_row) {
  const int rc = sqlite3_step(stmt);
  sqlite3_reset(stmt);
  if (rc != SQLITE_DONE) {
    // The batch cannot be completed: roll it back so that the file keeps the last commit.
    const std::uint64_t lost = counters_.rows_pending;
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    in_transaction_ = false;
    counters_.rows_pending = 0;
    buffered_ = 0;
    pending_frames_ = pending_samples_ = pending_events_ = 0;
    fail(rc, std::string("cannot store ") + what + "; " + std::to_string(lost) +
                 " uncommitted rows lost, everything committed before is intact");
  }
  if (count_row) ++counters_.rows_pending;
}

namespace {

// `first`: the parameter of the row's first column (1, or the start of a row in a batch).
void bind_frame(sqlite3_stmt* s, int first, const CanFrame& frame) {
  sqlite3_bind_double(s, first + frame_col<messages::kTs>(), frame.ts_s);
  sqlite3_bind_int64(s, first + frame_col<messages::kArbitrationId>(), frame.id);
  sqlite3_bind_int(s, first + frame_col<messages::kExtended>(), frame.extended() ? 1 : 0);
  sqlite3_bind_int(s, first + frame_col<messages::kRemote>(), frame.remote() ? 1 : 0);
  sqlite3_bind_int(s, first + frame_col<messages::kError>(), frame.error() ? 1 : 0);
  sqlite3_bind_int(s, first + frame_col<messages::kDlc>(), frame.len);
  const int bytes = frame.remote() ? 0 : (frame.len > kMaxFramePayload ? 64 : frame.len);
  sqlite3_bind_blob(s, first + frame_col<messages::kData>(), frame.data, bytes, SQLITE_STATIC);
}

}  // namespace

void Store::add_frame(const CanFrame& frame) {
  begin_if_needed();
  frame_buffer_[buffered_++] = frame;
  if (frame.ts_s > newest_t_s_) newest_t_s_ = frame.ts_s;
  ++counters_.rows_pending;
  if (buffered_ == kFrameBatch) flush_frames();
}

void Store::flush_frames() {
  if (buffered_ == 0) return;
  const std::size_t n = buffered_;
  buffered_ = 0;
  // add_frame counted these rows as pending already.
  if (n == kFrameBatch) {
    for (std::size_t i = 0; i < n; ++i)
      bind_frame(insert_frames_, static_cast<int>(messages::kTable.count * i + 1), frame_buffer_[i]);
    step_insert(insert_frames_, "frames", false);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      bind_frame(insert_frame_, 1, frame_buffer_[i]);
      step_insert(insert_frame_, "a frame", false);
    }
  }
  pending_frames_ += n;
}

void Store::add_sample(const Sample& x) {
  begin_if_needed();
  sqlite3_stmt* s = insert_sample_;
  // Parameters are one more than the column's index.
  sqlite3_bind_double(s, 1 + sample_col<samples::kT>(), x.t_s);
  bind_real_or_null(s, 1 + sample_col<samples::kN>(), x.n_rpm);
  bind_real_or_null(s, 1 + sample_col<samples::kP>(), x.P_kW);
  bind_real_or_null(s, 1 + sample_col<samples::kQ>(), x.Q_tph);
  bind_real_or_null(s, 1 + sample_col<samples::kHopperLevel>(), x.hopper_level);
  bind_real_or_null(s, 1 + sample_col<samples::kHours>(), x.hours);
  bind_real_or_null(s, 1 + sample_col<samples::kQPred>(), x.Q_pred_tph);
  bind_real_or_null(s, 1 + sample_col<samples::kPPred>(), x.P_pred_kW);
  bind_real_or_null(s, 1 + sample_col<samples::kQResid>(), x.Q_resid_tph);
  bind_real_or_null(s, 1 + sample_col<samples::kPResid>(), x.P_resid_kW);
  bind_real_or_null(s, 1 + sample_col<samples::kNSuggested>(), x.n_suggested_rpm);
  step_insert(s, "a sample", true);
  ++pending_samples_;
  if (x.t_s > newest_t_s_) newest_t_s_ = x.t_s;
}

void Store::add_event(double t_s, std::string_view kind, std::string_view detail) {
  begin_if_needed();
  sqlite3_stmt* s = insert_event_;
  sqlite3_bind_double(s, 1 + event_col<events::kT>(), t_s);
  sqlite3_bind_text(s, 1 + event_col<events::kKind>(), kind.data(), static_cast<int>(kind.size()), SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 1 + event_col<events::kDetail>(), detail.data(), static_cast<int>(detail.size()), SQLITE_TRANSIENT);
  step_insert(s, "an event", true);
  ++pending_events_;
}

void Store::set_plant(std::string_view key, std::string_view value) {
  begin_if_needed();
  sqlite3_stmt* s = set_plant_;
  sqlite3_bind_text(s, 1 + column_at<plant::kTable, plant::kKey>(), key.data(), static_cast<int>(key.size()), SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 1 + column_at<plant::kTable, plant::kValue>(), value.data(), static_cast<int>(value.size()),
                    SQLITE_TRANSIENT);
  step_insert(s, "a plant key", true);
}

bool Store::commit_if_due() {
  if (!in_transaction_) return false;
  if (counters_.rows_pending < options_.commit_rows) {
    const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                     transaction_start_).count();
    if (age < options_.commit_interval_s) return false;
  }
  commit();
  return true;
}

void Store::commit() {
  if (db_ == nullptr) return;
  if (in_transaction_) {
    flush_frames();
    const int rc = sqlite3_step(commit_);
    sqlite3_reset(commit_);
    if (rc != SQLITE_DONE) {
      const std::uint64_t lost = counters_.rows_pending;
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      in_transaction_ = false;
      counters_.rows_pending = 0;
      pending_frames_ = pending_samples_ = pending_events_ = 0;
      fail(rc, "commit failed; " + std::to_string(lost) +
                   " uncommitted rows lost, everything committed before is intact");
    }
    in_transaction_ = false;
    ++counters_.commits;
    counters_.frames_committed += pending_frames_;
    counters_.samples_committed += pending_samples_;
    counters_.events_committed += pending_events_;
    counters_.rows_pending = 0;
    pending_frames_ = pending_samples_ = pending_events_ = 0;
  }
  if (options_.retention_age_s > 0.0 || options_.retention_bytes > 0) {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_retention_).count() >= options_.retention_check_s) {
      last_retention_ = now;
      apply_retention();
    }
  }
}

std::int64_t Store::data_bytes() {
  auto pragma = [this](const char* sql) -> std::int64_t {
    sqlite3_stmt* stmt = nullptr;
    int rc = sqlite3_prepare_v2(db_, sql, -1, &stmt, nullptr);
    if (rc != SQLITE_OK) fail(rc, sql);
    rc = sqlite3_step(stmt);
    const std::int64_t v = rc == SQLITE_ROW ? sqlite3_column_int64(stmt, 0) : 0;
    sqlite3_finalize(stmt);
    return v;
  };
  return (pragma("PRAGMA page_count") - pragma("PRAGMA freelist_count")) * pragma("PRAGMA page_size");
}

void Store::apply_retention() {
  if (in_transaction_) commit();
  constexpr int kChunk = 20000;
  auto run = [this](const std::string& sql, double cutoff, int limit) -> int {
    sqlite3_stmt* stmt = nullptr;
    int rc = sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr);
    if (rc != SQLITE_OK) fail(rc, sql);
    sqlite3_bind_double(stmt, 1, cutoff);
    sqlite3_bind_int(stmt, 2, limit);
    rc = sqlite3_step(stmt);
    sqlite3_finalize(stmt);
    if (rc != SQLITE_DONE) fail(rc, "retention");
    return sqlite3_changes(db_);
  };
  // Oldest rows first (rowid order = arrival order), in chunks, each in its own transaction:
  // ?2 rows at most, those with `condition` (?1 the cutoff).
  auto oldest = [](const schema::Table& t, const std::string& condition) {
    return sql("DELETE FROM ", t, " WHERE rowid IN (SELECT rowid FROM ", t, " ORDER BY rowid LIMIT ?2) AND ", condition);
  };
  static const std::string kByAge[] = {oldest(messages::kTable, sql(messages::kTs, " < ?1")),
                                       oldest(samples::kTable, sql(samples::kT, " < ?1")),
                                       oldest(events::kTable, sql(events::kT, " < ?1"))};
  if (options_.retention_age_s > 0.0 && std::isfinite(newest_t_s_)) {
    const double cutoff = newest_t_s_ - options_.retention_age_s;
    for (const std::string& by_age : kByAge) {
      for (;;) {
        const int n = run(by_age, cutoff, kChunk);
        counters_.rows_deleted += static_cast<std::uint64_t>(n);
        if (n < kChunk) break;
      }
    }
  }
  if (options_.retention_bytes > 0) {
    static const std::string kOldest[] = {oldest(messages::kTable, "?1 = ?1"), oldest(samples::kTable, "?1 = ?1")};
    for (int pass = 0; pass < 1000 && data_bytes() > options_.retention_bytes; ++pass) {
      int deleted = 0;
      for (const std::string& by_size : kOldest) deleted += run(by_size, 0.0, kChunk / 4);
      counters_.rows_deleted += static_cast<std::uint64_t>(deleted);
      if (deleted == 0) break;
    }
  }
}

MessagesReader::MessagesReader(const std::string& path) : path_(path) {
  if (access(path.c_str(), R_OK) != 0) {
    throw StoreError(path + ": cannot read database: " + std::strerror(errno));
  }
  int rc = open_sqlite_read_only(path, &db_);
  if (rc == SQLITE_OK) {
    const std::string select = sql("SELECT ", all_columns(messages::kTable), " FROM ", messages::kTable, " ORDER BY rowid");
    rc = sqlite3_prepare_v2(db_, select.c_str(), -1, &select_, nullptr);
  }
  if (rc != SQLITE_OK) {
    const std::string why = rc_text(db_, rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError(path + ": not a python-can SQLite log (" + why + ")");
  }
}

MessagesReader::~MessagesReader() {
  sqlite3_finalize(select_);
  sqlite3_close(db_);
}

bool MessagesReader::next(CanFrame* out) {
  for (;;) {
    const int rc = sqlite3_step(select_);
    if (rc == SQLITE_DONE) return false;
    if (rc != SQLITE_ROW) throw StoreError(path_ + ": " + rc_text(db_, rc));
    CanFrame f;
    // A time stamp that is not a finite number (NULL, TEXT such as 'nan', inf) would read as 0
    // or as infinity: an unreadable row, counted.
    const int ts_type = sqlite3_column_type(select_, frame_col<messages::kTs>());
    f.ts_s = sqlite3_column_double(select_, frame_col<messages::kTs>());
    if ((ts_type != SQLITE_FLOAT && ts_type != SQLITE_INTEGER) || !std::isfinite(f.ts_s)) {
      ++bad_rows_;
      continue;
    }
    const std::int64_t id = sqlite3_column_int64(select_, frame_col<messages::kArbitrationId>());
    const bool ext = sqlite3_column_int(select_, frame_col<messages::kExtended>()) != 0;
    const bool remote = sqlite3_column_int(select_, frame_col<messages::kRemote>()) != 0;
    const bool error = sqlite3_column_int(select_, frame_col<messages::kError>()) != 0;
    const std::int64_t dlc = sqlite3_column_int64(select_, frame_col<messages::kDlc>());
    const void* blob = sqlite3_column_blob(select_, frame_col<messages::kData>());
    const int bytes = sqlite3_column_bytes(select_, frame_col<messages::kData>());
    if (id < 0 || id > 0x1FFFFFFF || (!ext && !error && id > 0x7FF) || dlc < 0 || dlc > 64 ||
        bytes > 64 || (!remote && bytes < dlc)) {
      ++bad_rows_;
      continue;
    }
    f.id = static_cast<std::uint32_t>(id);
    f.len = static_cast<std::uint8_t>(dlc);
    if (ext) f.flags |= kFrameExtended;
    if (remote) f.flags |= kFrameRemote;
    if (error) f.flags = static_cast<std::uint8_t>((f.flags & ~kFrameExtended) | kFrameError);
    if (dlc > 8) f.flags |= kFrameFd;
    if (!remote && blob != nullptr && dlc > 0) std::memcpy(f.data, blob, static_cast<std::size_t>(dlc));
    *out = f;
    return true;
  }
}

bool is_sqlite_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  char head[16] = {};
  const std::size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  return n == sizeof head && std::memcmp(head, "SQLite format 3", 16) == 0;
}

namespace {

// One row of a SELECT of all_columns(samples::kTable).
Sample read_sample_row(sqlite3_stmt* stmt) {
  Sample s;
  s.t_s = sqlite3_column_double(stmt, sample_col<samples::kT>());
  s.n_rpm = column_real(stmt, sample_col<samples::kN>());
  s.P_kW = column_real(stmt, sample_col<samples::kP>());
  s.Q_tph = column_real(stmt, sample_col<samples::kQ>());
  s.hopper_level = column_real(stmt, sample_col<samples::kHopperLevel>());
  s.hours = column_real(stmt, sample_col<samples::kHours>());
  s.Q_pred_tph = column_real(stmt, sample_col<samples::kQPred>());
  s.P_pred_kW = column_real(stmt, sample_col<samples::kPPred>());
  s.Q_resid_tph = column_real(stmt, sample_col<samples::kQResid>());
  s.P_resid_kW = column_real(stmt, sample_col<samples::kPResid>());
  s.n_suggested_rpm = column_real(stmt, sample_col<samples::kNSuggested>());
  return s;
}

// One row of a SELECT of all_columns(events::kTable).
Event read_event_row(sqlite3_stmt* stmt) {
  return Event{column_real(stmt, event_col<events::kT>()), column_text(stmt, event_col<events::kKind>()),
               column_text(stmt, event_col<events::kDetail>())};
}

}  // namespace

StoreSummary summarize_store(const std::string& path, std::size_t latest_samples,
                             std::size_t latest_events) {
  ReadOnlyDb db(path);
  StoreSummary out;
  out.user_version = static_cast<int>(db.scalar("PRAGMA user_version"));
  if (!db.has_table(messages::kTable))
    throw StoreError(path + ": no " + messages::kTable.name + " table: not a logger database");
  {
    // A damaged file must not read as a short, healthy one.
    sqlite3_stmt* check = db.prepare("PRAGMA quick_check(1)");
    const int rc = sqlite3_step(check);
    const std::string verdict = rc == SQLITE_ROW ? column_text(check, 0) : rc_text(db.db, rc);
    sqlite3_finalize(check);
    if (verdict != "ok") throw StoreError(path + ": the database is damaged (" + verdict + ")");
  }
  if (db.has_table(plant::kTable)) {
    sqlite3_stmt* stmt = db.prepare(sql("SELECT ", plant::kKey, ", ", plant::kValue, " FROM ", plant::kTable, " ORDER BY ", plant::kKey));
    int rc;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) out.plant.emplace_back(column_text(stmt, 0), column_text(stmt, 1));
    db.finish(stmt, rc);
  }
  out.frames = static_cast<std::uint64_t>(db.scalar(sql("SELECT COUNT(*) FROM ", messages::kTable)));
  out.error_frames =
      static_cast<std::uint64_t>(db.scalar(sql("SELECT COUNT(*) FROM ", messages::kTable, " WHERE ", messages::kError, " != 0")));
  out.first_t_s = db.scalar(sql("SELECT MIN(", messages::kTs, ") FROM ", messages::kTable));
  out.last_t_s = db.scalar(sql("SELECT MAX(", messages::kTs, ") FROM ", messages::kTable));
  if (db.has_table(samples::kTable)) {
    out.samples = static_cast<std::uint64_t>(db.scalar(sql("SELECT COUNT(*) FROM ", samples::kTable)));
    out.Q_resid_rms_tph = std::sqrt(db.scalar(sql("SELECT AVG(", samples::kQResid, "*", samples::kQResid, ") FROM ", samples::kTable)));
    out.P_resid_rms_kW = std::sqrt(db.scalar(sql("SELECT AVG(", samples::kPResid, "*", samples::kPResid, ") FROM ", samples::kTable)));
    out.Q_resid_mean_tph = db.scalar(sql("SELECT AVG(", samples::kQResid, ") FROM ", samples::kTable));
    out.P_resid_mean_kW = db.scalar(sql("SELECT AVG(", samples::kPResid, ") FROM ", samples::kTable));
    sqlite3_stmt* stmt =
        db.prepare(sql("SELECT ", all_columns(samples::kTable), " FROM ", samples::kTable, " ORDER BY rowid DESC LIMIT ?1"));
    sqlite3_bind_int64(stmt, 1, static_cast<sqlite3_int64>(latest_samples));
    int rc;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) out.latest_samples.insert(out.latest_samples.begin(), read_sample_row(stmt));
    db.finish(stmt, rc);
  }
  if (db.has_table(events::kTable)) {
    out.events = static_cast<std::uint64_t>(db.scalar(sql("SELECT COUNT(*) FROM ", events::kTable)));
    sqlite3_stmt* stmt =
        db.prepare(sql("SELECT ", all_columns(events::kTable), " FROM ", events::kTable, " ORDER BY rowid DESC LIMIT ?1"));
    sqlite3_bind_int64(stmt, 1, static_cast<sqlite3_int64>(latest_events));
    int rc;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) out.latest_events.insert(out.latest_events.begin(), read_event_row(stmt));
    db.finish(stmt, rc);
  }
  return out;
}

std::vector<Sample> read_samples(const std::string& path) {
  ReadOnlyDb db(path);
  sqlite3_stmt* stmt =
      db.prepare(sql("SELECT ", all_columns(samples::kTable), " FROM ", samples::kTable, " ORDER BY ", samples::kT, ", rowid"));
  std::vector<Sample> out;
  int rc;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) out.push_back(read_sample_row(stmt));
  db.finish(stmt, rc);
  return out;
}

std::vector<Event> read_events(const std::string& path) {
  ReadOnlyDb db(path);
  sqlite3_stmt* stmt = db.prepare(sql("SELECT ", all_columns(events::kTable), " FROM ", events::kTable, " ORDER BY rowid"));
  std::vector<Event> out;
  int rc;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) out.push_back(read_event_row(stmt));
  db.finish(stmt, rc);
  return out;
}

}  // namespace auger::logger
