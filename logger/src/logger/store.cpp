// The logger's SQLite database (store.hpp): opening with an integrity check, WAL and the schema
// version, batched inserts, commits, retention, and the read-only readers of what was stored.
#include "auger/logger/store.hpp"
#include "auger/logger/sqlite_read_only.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <cstring>

namespace auger::logger {

namespace {

const char* kSchema =
    "CREATE TABLE IF NOT EXISTS messages (ts REAL, arbitration_id INTEGER, extended INTEGER, "
    "remote INTEGER, error INTEGER, dlc INTEGER, data BLOB);"
    "CREATE TABLE IF NOT EXISTS samples (t_s REAL NOT NULL, n_rpm REAL, P_kW REAL, Q_tph REAL, "
    "hopper_level REAL, hours REAL, Q_pred_tph REAL, P_pred_kW REAL, Q_resid_tph REAL, "
    "P_resid_kW REAL, n_suggested_rpm REAL);"
    "CREATE TABLE IF NOT EXISTS events (t_s REAL, kind TEXT, detail TEXT);"
    "CREATE TABLE IF NOT EXISTS plant (key TEXT PRIMARY KEY, value TEXT);";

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
  // Finalizes a statement stepped to its end: anything but SQLITE_DONE (a malformed file, an
  // I/O error) is an error, not a short answer.
  void finish(sqlite3_stmt* stmt, int rc) {
    sqlite3_finalize(stmt);
    if (rc != SQLITE_DONE) throw StoreError(path + ": " + rc_text(db, rc));
  }
  bool has_table(const char* name) {
    sqlite3_stmt* stmt = prepare("SELECT 1 FROM sqlite_master WHERE type='table' AND name=?1");
    sqlite3_bind_text(stmt, 1, name, -1, SQLITE_STATIC);
    const bool found = sqlite3_step(stmt) == SQLITE_ROW;
    sqlite3_finalize(stmt);
    return found;
  }
  double scalar(const char* sql) {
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
    exec(kSchema);
    exec("PRAGMA user_version=1");
    exec("COMMIT");
    auto prepare = [this](const char* sql, sqlite3_stmt** out) {
      const int r = sqlite3_prepare_v3(db_, sql, -1, SQLITE_PREPARE_PERSISTENT, out, nullptr);
      if (r != SQLITE_OK) fail(r, std::string("cannot prepare ") + sql);
    };
    prepare("INSERT INTO messages VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)", &insert_frame_);
    // Frames go in kFrameBatch rows per statement: a fraction of the per-statement cost each.
    std::string batch_sql = "INSERT INTO messages VALUES ";
    for (std::size_t r = 0; r < kFrameBatch; ++r) batch_sql += r == 0 ? "(?,?,?,?,?,?,?)" : ",(?,?,?,?,?,?,?)";
    prepare(batch_sql.c_str(), &insert_frames_);
    prepare("INSERT INTO samples VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)",
            &insert_sample_);
    prepare("INSERT INTO events VALUES (?1, ?2, ?3)", &insert_event_);
    prepare("INSERT OR REPLACE INTO plant VALUES (?1, ?2)", &set_plant_);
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
  auto query = [this](const char* sql, double* a, double* b) {
    sqlite3_stmt* stmt = nullptr;
    int rc = sqlite3_prepare_v2(db_, sql, -1, &stmt, nullptr);
    if (rc != SQLITE_OK) fail(rc, std::string("cannot read where the data ends (") + sql + ")");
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
  query("SELECT COUNT(*), MAX(ts) FROM messages", &n, &last);
  e.frames = static_cast<std::uint64_t>(n);
  e.last_frame_s = last;
  if (e.frames > 0 && std::isfinite(last)) {
    sqlite3_stmt* stmt = nullptr;
    int rc = sqlite3_prepare_v2(db_, "SELECT COUNT(*) FROM messages WHERE ts = ?1", -1, &stmt, nullptr);
    if (rc != SQLITE_OK) fail(rc, "cannot read where the data ends");
    sqlite3_bind_double(stmt, 1, last);
    rc = sqlite3_step(stmt);
    if (rc == SQLITE_ROW) e.frames_at_last = static_cast<std::uint64_t>(sqlite3_column_int64(stmt, 0));
    sqlite3_finalize(stmt);
  }
  query("SELECT MAX(t_s) FROM samples", &e.last_sample_s, nullptr);
  query("SELECT MAX(t_s) FROM events", &e.last_event_s, nullptr);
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

void bind_frame(sqlite3_stmt* s, int first, const CanFrame& frame) {
  sqlite3_bind_double(s, first, frame.ts_s);
  sqlite3_bind_int64(s, first + 1, frame.id);
  sqlite3_bind_int(s, first + 2, frame.extended() ? 1 : 0);
  sqlite3_bind_int(s, first + 3, frame.remote() ? 1 : 0);
  sqlite3_bind_int(s, first + 4, frame.error() ? 1 : 0);
  sqlite3_bind_int(s, first + 5, frame.len);
  const int bytes = frame.remote() ? 0 : (frame.len > kMaxFramePayload ? 64 : frame.len);
  sqlite3_bind_blob(s, first + 6, frame.data, bytes, SQLITE_STATIC);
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
    for (std::size_t i = 0; i < n; ++i) bind_frame(insert_frames_, static_cast<int>(7 * i + 1), frame_buffer_[i]);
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
  sqlite3_bind_double(s, 1, x.t_s);
  bind_real_or_null(s, 2, x.n_rpm);
  bind_real_or_null(s, 3, x.P_kW);
  bind_real_or_null(s, 4, x.Q_tph);
  bind_real_or_null(s, 5, x.hopper_level);
  bind_real_or_null(s, 6, x.hours);
  bind_real_or_null(s, 7, x.Q_pred_tph);
  bind_real_or_null(s, 8, x.P_pred_kW);
  bind_real_or_null(s, 9, x.Q_resid_tph);
  bind_real_or_null(s, 10, x.P_resid_kW);
  bind_real_or_null(s, 11, x.n_suggested_rpm);
  step_insert(s, "a sample", true);
  ++pending_samples_;
  if (x.t_s > newest_t_s_) newest_t_s_ = x.t_s;
}

void Store::add_event(double t_s, std::string_view kind, std::string_view detail) {
  begin_if_needed();
  sqlite3_stmt* s = insert_event_;
  sqlite3_bind_double(s, 1, t_s);
  sqlite3_bind_text(s, 2, kind.data(), static_cast<int>(kind.size()), SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 3, detail.data(), static_cast<int>(detail.size()), SQLITE_TRANSIENT);
  step_insert(s, "an event", true);
  ++pending_events_;
}

void Store::set_plant(std::string_view key, std::string_view value) {
  begin_if_needed();
  sqlite3_stmt* s = set_plant_;
  sqlite3_bind_text(s, 1, key.data(), static_cast<int>(key.size()), SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 2, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT);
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
  auto run = [this](const char* sql, double cutoff, int limit) -> int {
    sqlite3_stmt* stmt = nullptr;
    int rc = sqlite3_prepare_v2(db_, sql, -1, &stmt, nullptr);
    if (rc != SQLITE_OK) fail(rc, sql);
    sqlite3_bind_double(stmt, 1, cutoff);
    sqlite3_bind_int(stmt, 2, limit);
    rc = sqlite3_step(stmt);
    sqlite3_finalize(stmt);
    if (rc != SQLITE_DONE) fail(rc, "retention");
    return sqlite3_changes(db_);
  };
  // Oldest rows first (rowid order = arrival order), in chunks, each in its own transaction.
  static const char* kByAge[] = {
      "DELETE FROM messages WHERE rowid IN (SELECT rowid FROM messages ORDER BY rowid LIMIT ?2) "
      "AND ts < ?1",
      "DELETE FROM samples WHERE rowid IN (SELECT rowid FROM samples ORDER BY rowid LIMIT ?2) "
      "AND t_s < ?1",
      "DELETE FROM events WHERE rowid IN (SELECT rowid FROM events ORDER BY rowid LIMIT ?2) "
      "AND t_s < ?1"};
  if (options_.retention_age_s > 0.0 && std::isfinite(newest_t_s_)) {
    const double cutoff = newest_t_s_ - options_.retention_age_s;
    for (const char* sql : kByAge) {
      for (;;) {
        const int n = run(sql, cutoff, kChunk);
        counters_.rows_deleted += static_cast<std::uint64_t>(n);
        if (n < kChunk) break;
      }
    }
  }
  if (options_.retention_bytes > 0) {
    static const char* kOldest[] = {
        "DELETE FROM messages WHERE rowid IN (SELECT rowid FROM messages ORDER BY rowid LIMIT ?2) "
        "AND ?1 = ?1",
        "DELETE FROM samples WHERE rowid IN (SELECT rowid FROM samples ORDER BY rowid LIMIT ?2) "
        "AND ?1 = ?1"};
    for (int pass = 0; pass < 1000 && data_bytes() > options_.retention_bytes; ++pass) {
      int deleted = 0;
      for (const char* sql : kOldest) deleted += run(sql, 0.0, kChunk / 4);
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
    rc = sqlite3_prepare_v2(db_,
                            "SELECT ts, arbitration_id, extended, remote, error, dlc, data FROM "
                            "messages ORDER BY rowid",
                            -1, &select_, nullptr);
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
    const int ts_type = sqlite3_column_type(select_, 0);
    f.ts_s = sqlite3_column_double(select_, 0);
    if ((ts_type != SQLITE_FLOAT && ts_type != SQLITE_INTEGER) || !std::isfinite(f.ts_s)) {
      ++bad_rows_;
      continue;
    }
    const std::int64_t id = sqlite3_column_int64(select_, 1);
    const bool ext = sqlite3_column_int(select_, 2) != 0;
    const bool remote = sqlite3_column_int(select_, 3) != 0;
    const bool error = sqlite3_column_int(select_, 4) != 0;
    const std::int64_t dlc = sqlite3_column_int64(select_, 5);
    const void* blob = sqlite3_column_blob(select_, 6);
    const int bytes = sqlite3_column_bytes(select_, 6);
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

Sample read_sample_row(sqlite3_stmt* stmt) {
  Sample s;
  s.t_s = sqlite3_column_double(stmt, 0);
  s.n_rpm = column_real(stmt, 1);
  s.P_kW = column_real(stmt, 2);
  s.Q_tph = column_real(stmt, 3);
  s.hopper_level = column_real(stmt, 4);
  s.hours = column_real(stmt, 5);
  s.Q_pred_tph = column_real(stmt, 6);
  s.P_pred_kW = column_real(stmt, 7);
  s.Q_resid_tph = column_real(stmt, 8);
  s.P_resid_kW = column_real(stmt, 9);
  s.n_suggested_rpm = column_real(stmt, 10);
  return s;
}

constexpr const char* kSampleColumns =
    "t_s, n_rpm, P_kW, Q_tph, hopper_level, hours, Q_pred_tph, P_pred_kW, Q_resid_tph, "
    "P_resid_kW, n_suggested_rpm";

}  // namespace

StoreSummary summarize_store(const std::string& path, std::size_t latest_samples,
                             std::size_t latest_events) {
  ReadOnlyDb db(path);
  StoreSummary out;
  out.user_version = static_cast<int>(db.scalar("PRAGMA user_version"));
  if (!db.has_table("messages")) throw StoreError(path + ": no messages table: not a logger database");
  {
    // A damaged file must not read as a short, healthy one.
    sqlite3_stmt* check = db.prepare("PRAGMA quick_check(1)");
    const int rc = sqlite3_step(check);
    const std::string verdict = rc == SQLITE_ROW ? column_text(check, 0) : rc_text(db.db, rc);
    sqlite3_finalize(check);
    if (verdict != "ok") throw StoreError(path + ": the database is damaged (" + verdict + ")");
  }
  if (db.has_table("plant")) {
    sqlite3_stmt* stmt = db.prepare("SELECT key, value FROM plant ORDER BY key");
    int rc;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) out.plant.emplace_back(column_text(stmt, 0), column_text(stmt, 1));
    db.finish(stmt, rc);
  }
  out.frames = static_cast<std::uint64_t>(db.scalar("SELECT COUNT(*) FROM messages"));
  out.error_frames = static_cast<std::uint64_t>(db.scalar("SELECT COUNT(*) FROM messages WHERE error != 0"));
  out.first_t_s = db.scalar("SELECT MIN(ts) FROM messages");
  out.last_t_s = db.scalar("SELECT MAX(ts) FROM messages");
  if (db.has_table("samples")) {
    out.samples = static_cast<std::uint64_t>(db.scalar("SELECT COUNT(*) FROM samples"));
    out.Q_resid_rms_tph = std::sqrt(db.scalar("SELECT AVG(Q_resid_tph*Q_resid_tph) FROM samples"));
    out.P_resid_rms_kW = std::sqrt(db.scalar("SELECT AVG(P_resid_kW*P_resid_kW) FROM samples"));
    out.Q_resid_mean_tph = db.scalar("SELECT AVG(Q_resid_tph) FROM samples");
    out.P_resid_mean_kW = db.scalar("SELECT AVG(P_resid_kW) FROM samples");
    const std::string sql = std::string("SELECT ") + kSampleColumns +
                            " FROM samples ORDER BY rowid DESC LIMIT ?1";
    sqlite3_stmt* stmt = db.prepare(sql.c_str());
    sqlite3_bind_int64(stmt, 1, static_cast<sqlite3_int64>(latest_samples));
    int rc;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) out.latest_samples.insert(out.latest_samples.begin(), read_sample_row(stmt));
    db.finish(stmt, rc);
  }
  if (db.has_table("events")) {
    out.events = static_cast<std::uint64_t>(db.scalar("SELECT COUNT(*) FROM events"));
    sqlite3_stmt* stmt = db.prepare("SELECT t_s, kind, detail FROM events ORDER BY rowid DESC LIMIT ?1");
    sqlite3_bind_int64(stmt, 1, static_cast<sqlite3_int64>(latest_events));
    int rc;
    while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
      out.latest_events.insert(out.latest_events.begin(),
                               Event{column_real(stmt, 0), column_text(stmt, 1), column_text(stmt, 2)});
    }
    db.finish(stmt, rc);
  }
  return out;
}

std::vector<Sample> read_samples(const std::string& path) {
  ReadOnlyDb db(path);
  const std::string sql = std::string("SELECT ") + kSampleColumns + " FROM samples ORDER BY t_s, rowid";
  sqlite3_stmt* stmt = db.prepare(sql.c_str());
  std::vector<Sample> out;
  int rc;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) out.push_back(read_sample_row(stmt));
  db.finish(stmt, rc);
  return out;
}

std::vector<Event> read_events(const std::string& path) {
  ReadOnlyDb db(path);
  sqlite3_stmt* stmt = db.prepare("SELECT t_s, kind, detail FROM events ORDER BY rowid");
  std::vector<Event> out;
  int rc;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
    out.push_back(Event{column_real(stmt, 0), column_text(stmt, 1), column_text(stmt, 2)});
  }
  db.finish(stmt, rc);
  return out;
}

}  // namespace auger::logger
