// The SQLite store: the schema contract, python-can compatibility, batching, retention,
// crash safety (kill -9 mid-write), full disk and read-only files as clear errors.
#include <doctest/doctest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <grp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "auger/logger/store/store.hpp"
#include "logger_test_util.hpp"

using namespace auger::logger;
using auger::logger::test::ScratchDir;

namespace {

CanFrame numbered(std::uint32_t i) {
  CanFrame f;
  f.ts_s = 1000.0 + i * 0.001;
  f.id = i % 0x7FF;
  f.len = 8;
  std::memcpy(f.data, &i, sizeof i);
  return f;
}

struct Db {
  sqlite3* db = nullptr;
  explicit Db(const std::string& path) { REQUIRE(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK); }
  ~Db() { sqlite3_close(db); }
  std::vector<std::vector<std::string>> rows(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    REQUIRE(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK);
    std::vector<std::vector<std::string>> out;
    while (sqlite3_step(s) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int c = 0; c < sqlite3_column_count(s); ++c) {
        const unsigned char* t = sqlite3_column_text(s, c);
        row.push_back(t ? reinterpret_cast<const char*>(t) : "NULL");
      }
      out.push_back(row);
    }
    sqlite3_finalize(s);
    return out;
  }
  std::string one(const std::string& sql) {
    auto r = rows(sql);
    return r.empty() ? "" : r[0][0];
  }
};

}  // namespace

TEST_CASE("the schema is the contract") {
  ScratchDir dir("store");
  const std::string path = dir.file("a.sqlite");
  { Store s(path); }
  Db db(path);
  CHECK(db.one("PRAGMA user_version") == "1");
  CHECK(db.one("PRAGMA journal_mode") == "wal");
  auto columns = [&](const char* table) {
    std::vector<std::pair<std::string, std::string>> out;
    for (auto& r : db.rows(std::string("PRAGMA table_info(") + table + ")")) out.emplace_back(r[1], r[2]);
    return out;
  };
  using C = std::vector<std::pair<std::string, std::string>>;
  // python-can's SqliteWriter schema, column for column.
  CHECK(columns("messages") == C{{"ts", "REAL"}, {"arbitration_id", "INTEGER"}, {"extended", "INTEGER"},
                                 {"remote", "INTEGER"}, {"error", "INTEGER"}, {"dlc", "INTEGER"}, {"data", "BLOB"}});
  CHECK(columns("samples") == C{{"t_s", "REAL"}, {"n_rpm", "REAL"}, {"P_kW", "REAL"}, {"Q_tph", "REAL"},
                                {"hopper_level", "REAL"}, {"hours", "REAL"}, {"Q_pred_tph", "REAL"},
                                {"P_pred_kW", "REAL"}, {"Q_resid_tph", "REAL"}, {"P_resid_kW", "REAL"},
                                {"n_suggested_rpm", "REAL"}});
  CHECK(columns("events") == C{{"t_s", "REAL"}, {"kind", "TEXT"}, {"detail", "TEXT"}});
  CHECK(columns("plant") == C{{"key", "TEXT"}, {"value", "TEXT"}});
  CHECK(db.one("SELECT \"notnull\" FROM pragma_table_info('samples') WHERE name='t_s'") == "1");
  // The CREATE text itself (what `sqlite3 F .schema` prints and docs/logger.md shows), byte for
  // byte: the statements are built from store_schema.hpp, and this holds them to the file format.
  auto create = [&](const char* table) { return db.one(std::string("SELECT sql FROM sqlite_master WHERE name='") + table + "'"); };
  CHECK(create("messages") == "CREATE TABLE messages (ts REAL, arbitration_id INTEGER, extended INTEGER, remote INTEGER, "
                              "error INTEGER, dlc INTEGER, data BLOB)");
  CHECK(create("samples") == "CREATE TABLE samples (t_s REAL NOT NULL, n_rpm REAL, P_kW REAL, Q_tph REAL, hopper_level REAL, "
                             "hours REAL, Q_pred_tph REAL, P_pred_kW REAL, Q_resid_tph REAL, P_resid_kW REAL, "
                             "n_suggested_rpm REAL)");
  CHECK(create("events") == "CREATE TABLE events (t_s REAL, kind TEXT, detail TEXT)");
  CHECK(create("plant") == "CREATE TABLE plant (key TEXT PRIMARY KEY, value TEXT)");
  CHECK(db.one("SELECT group_concat(name, ',') FROM (SELECT name FROM sqlite_master WHERE type='table' ORDER BY rowid)") ==
        "messages,samples,events,plant");
}

TEST_CASE("frames, samples, events and plant keys read back") {
  ScratchDir dir("store");
  const std::string path = dir.file("b.sqlite");
  {
    Store s(path);
    CanFrame ext = numbered(1);
    ext.flags = kFrameExtended;
    ext.id = 0x18FF5010;
    s.add_frame(ext);
    CanFrame rtr;
    rtr.ts_s = 2.0;
    rtr.id = 0x123;
    rtr.flags = kFrameRemote;
    rtr.len = 4;
    s.add_frame(rtr);
    CanFrame err;
    err.ts_s = 3.0;
    err.flags = kFrameError;
    err.id = 0x40;
    err.len = 8;
    s.add_frame(err);
    CanFrame fd;
    fd.ts_s = 4.0;
    fd.id = 0x321;
    fd.flags = kFrameFd;
    fd.len = 64;
    for (int i = 0; i < 64; ++i) fd.data[i] = static_cast<std::uint8_t>(i);
    s.add_frame(fd);
    Sample x;
    x.t_s = 5.0;
    x.n_rpm = 60.0;
    x.Q_tph = 2.5;  // the rest stays NaN -> NULL
    s.add_sample(x);
    s.add_event(6.0, "bus_off", "bus-off");
    s.set_plant("D_mm", "160");
    s.set_plant("D_mm", "200");  // replaced
    s.close();
    CHECK(s.counters().frames_committed == 4);
    CHECK(s.counters().samples_committed == 1);
    CHECK(s.counters().events_committed == 1);
  }
  MessagesReader r(path);
  std::vector<CanFrame> frames;
  CanFrame f;
  while (r.next(&f)) frames.push_back(f);
  REQUIRE(frames.size() == 4);
  CHECK(frames[0].extended());
  CHECK(frames[0].id == 0x18FF5010);
  CHECK(frames[1].remote());
  CHECK(frames[1].len == 4);
  CHECK(frames[2].error());
  CHECK(frames[2].id == 0x40);
  CHECK(frames[3].len == 64);
  CHECK(frames[3].data[63] == 63);
  const auto samples = read_samples(path);
  REQUIRE(samples.size() == 1);
  CHECK(samples[0].n_rpm == 60.0);
  CHECK(std::isnan(samples[0].P_kW));
  const auto events = read_events(path);
  REQUIRE(events.size() == 1);
  CHECK(events[0].kind == "bus_off");
  Db db(path);
  CHECK(db.one("SELECT value FROM plant WHERE key='D_mm'") == "200");
  CHECK(db.one("SELECT COUNT(*) FROM samples WHERE P_kW IS NULL") == "1");
  CHECK(is_sqlite_file(path));
}

TEST_CASE("batches commit by row count and by time") {
  ScratchDir dir("store");
  StoreOptions o;
  o.commit_rows = 10;
  o.commit_interval_s = 3600.0;
  Store s(dir.file("c.sqlite"), o);
  for (std::uint32_t i = 0; i < 9; ++i) {
    s.add_frame(numbered(i));
    CHECK_FALSE(s.commit_if_due());
  }
  s.add_frame(numbered(9));
  CHECK(s.commit_if_due());
  CHECK(s.counters().frames_committed == 10);
  CHECK(s.counters().rows_pending == 0);

  // By time: never before the interval since the batch began, and once it has passed. Waits on the
  // condition itself; no wall-clock limit (a loaded machine only makes it later).
  StoreOptions t;
  t.commit_interval_s = 0.05;
  Store s2(dir.file("d.sqlite"), t);
  const auto before = std::chrono::steady_clock::now();
  s2.add_frame(numbered(0));
  bool committed = false;
  for (int k = 0; k < 100000 && !committed; ++k) {
    committed = s2.commit_if_due();
    if (!committed) usleep(1000);
  }
  REQUIRE(committed);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count() >= 0.05);
  CHECK(s2.counters().frames_committed == 1);
  CHECK_FALSE(s2.commit_if_due());  // nothing pending
}

TEST_CASE("retention by age and by size") {
  ScratchDir dir("store");
  SUBCASE("age") {
    StoreOptions o;
    o.retention_age_s = 10.0;
    o.retention_check_s = 0.0;
    const std::string path = dir.file("age.sqlite");
    Store s(path, o);
    for (int i = 0; i < 100; ++i) {
      CanFrame f = numbered(static_cast<std::uint32_t>(i));
      f.ts_s = i;  // 0..99 s
      s.add_frame(f);
      Sample x;
      x.t_s = i;
      s.add_sample(x);
    }
    s.commit();
    Db db(path);
    CHECK(db.one("SELECT MIN(ts) FROM messages") == "89.0");
    CHECK(db.one("SELECT COUNT(*) FROM messages") == "11");
    CHECK(db.one("SELECT MIN(t_s) FROM samples") == "89.0");
    CHECK(s.counters().rows_deleted == 178);
  }
  SUBCASE("size") {
    StoreOptions o;
    o.retention_bytes = 400000;
    o.retention_check_s = 0.0;
    const std::string path = dir.file("size.sqlite");
    Store s(path, o);
    for (std::uint32_t i = 0; i < 40000; ++i) {
      s.add_frame(numbered(i));
      if (i % 5000 == 4999) s.commit();
    }
    s.commit();
    CHECK(s.counters().rows_deleted > 0);
    Db db(path);
    const long long pages = std::stoll(db.one("PRAGMA page_count"));
    const long long free_pages = std::stoll(db.one("PRAGMA freelist_count"));
    const long long page = std::stoll(db.one("PRAGMA page_size"));
    CHECK((pages - free_pages) * page <= 400000);
    // The newest frames are the ones kept.
    CHECK(db.one("SELECT MAX(rowid) FROM messages") == "40000");
  }
}

TEST_CASE("kill -9 in the middle of writing: the file opens, passes integrity_check and holds every committed frame") {
  ScratchDir dir("crash");
  const std::string path = dir.file("crash.sqlite");
  int pipe_fd[2];
  REQUIRE(pipe(pipe_fd) == 0);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    close(pipe_fd[0]);
    try {
      StoreOptions o;
      o.commit_rows = 2000;
      Store s(path, o);
      for (std::uint32_t i = 0;; ++i) {
        s.add_frame(numbered(i));
        if (s.commit_if_due()) {
          const std::uint64_t committed = s.counters().frames_committed;
          if (write(pipe_fd[1], &committed, sizeof committed) != sizeof committed) _exit(3);
        }
      }
    } catch (...) {
      _exit(2);
    }
  }
  close(pipe_fd[1]);
  std::uint64_t last = 0, got = 0;
  int commits = 0;
  while (commits < 25 && read(pipe_fd[0], &got, sizeof got) == sizeof got) {
    last = got;
    ++commits;
  }
  // The child keeps writing a new batch while we kill it.
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  // Commits that were reported after our last read are also in the file: read what is left.
  while (read(pipe_fd[0], &got, sizeof got) == sizeof got) last = got;
  close(pipe_fd[0]);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(last >= 25 * 2000);
  {
    Db db(path);
    CHECK(db.one("PRAGMA integrity_check") == "ok");
    const long long n = std::stoll(db.one("SELECT COUNT(*) FROM messages"));
    CHECK(static_cast<std::uint64_t>(n) >= last);
    CHECK(n % 2000 == 0);  // whole batches only
    // Frame i holds i: every frame up to the last commit, in order, none missing.
    CHECK(db.one("SELECT COUNT(*) FROM messages WHERE abs((ts - 1000.0) * 1000.0 - (rowid - 1)) > 0.01") == "0");
    CHECK(db.one("SELECT MAX(rowid) FROM messages") == std::to_string(n));
  }
  // And the logger reopens it and goes on.
  Store again(path);
  again.add_frame(numbered(0));
  again.close();
}

TEST_CASE("a full disk is a clear error and what was committed stays") {
  ScratchDir dir("full");
  const std::string path = dir.file("full.sqlite");
  Store s(path);
  for (std::uint32_t i = 0; i < 100; ++i) s.add_frame(numbered(i));
  s.commit();
  // Limit the file to its present size: the next pages do not fit, as on a full disk.
  REQUIRE(sqlite3_exec(s.handle(), "PRAGMA max_page_count = 1", nullptr, nullptr, nullptr) == SQLITE_OK);
  bool thrown = false;
  try {
    for (std::uint32_t i = 100; i < 200000; ++i) {
      s.add_frame(numbered(i));
      if (i % 10000 == 0) s.commit();
    }
    s.commit();
  } catch (const StoreError& e) {
    thrown = true;
    const std::string what = e.what();
    CHECK(what.find(path) != std::string::npos);
    CHECK(what.find("disk full") != std::string::npos);
    CHECK(what.find("committed before is intact") != std::string::npos);
  }
  CHECK(thrown);
  Db db(path);
  CHECK(db.one("PRAGMA integrity_check") == "ok");
  CHECK(db.one("SELECT COUNT(*) FROM messages") == "100");
}

TEST_CASE("a read-only file or folder is a clear error") {
  ScratchDir dir("ro");
  CHECK_THROWS_WITH_AS(Store(dir.file("no/such/folder/x.sqlite")), doctest::Contains("cannot open database"), StoreError);
  CHECK_THROWS_WITH_AS(MessagesReader(dir.file("missing.db")), doctest::Contains("missing.db"), StoreError);
  // A file that is not a database.
  auger::logger::test::write_text(dir.file("text.db"), "this is not sqlite, but long enough to have a header......\n");
  CHECK_THROWS_AS(Store(dir.file("text.db")), StoreError);
}

namespace {

// What Store(path) throws, or "" when it opens.
std::string store_open_error(const std::string& path) {
  try {
    Store s(path);
  } catch (const StoreError& e) {
    return e.what();
  }
  return "";
}

// What `run` returns, run as the user nobody (uid and gid 65534) in a forked child when this
// process is root, who may write any file and folder: root's write permission would hide the
// read-only path. As this user otherwise.
std::string as_unprivileged(const std::function<std::string()>& run) {
  if (geteuid() != 0) return run();
  int fd[2];
  REQUIRE(pipe(fd) == 0);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    close(fd[0]);
    std::string what;
    if (setgroups(0, nullptr) != 0 || setgid(65534) != 0 || setuid(65534) != 0 || geteuid() == 0)
      what = "could not drop root: " + std::string(std::strerror(errno));
    else
      what = run();
    const ssize_t n = write(fd[1], what.data(), what.size());
    _exit(n == static_cast<ssize_t>(what.size()) ? 0 : 1);
  }
  close(fd[1]);
  std::string what;
  char buf[512];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) what.append(buf, static_cast<std::size_t>(n));
  close(fd[0]);
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  return what;
}

std::string store_open_error_unprivileged(const std::string& path) {
  return as_unprivileged([&path] { return store_open_error(path); });
}

}  // namespace

// Run as root too (CI is): the write-protected file is opened as nobody in a child. The folder is
// one nobody may enter (mode 0755 in /tmp) so that the file is found and only its mode refuses.
TEST_CASE("a write-protected database file is a clear error, as any user") {
  char templ[] = "/tmp/auger-store-ro-XXXXXX";
  REQUIRE(mkdtemp(templ) != nullptr);
  const std::string folder = templ, path = folder + "/ro.sqlite";
  { Store s(path); }
  REQUIRE(chmod(folder.c_str(), 0755) == 0);
  REQUIRE(chmod(path.c_str(), 0444) == 0);
  const std::string what = store_open_error_unprivileged(path);
  INFO("Store(" << path << ") as " << std::string(geteuid() == 0 ? "nobody" : "this user") << ": " << what);
  CHECK(what.find("read-only") != std::string::npos);
  CHECK(what.find(path) != std::string::npos);
  // A file the user may write opens.
  REQUIRE(chmod(path.c_str(), 0666) == 0);
  REQUIRE(chmod(folder.c_str(), 0777) == 0);
  CHECK(store_open_error_unprivileged(path) == "");
  std::error_code ec;
  std::filesystem::remove_all(folder, ec);
}

TEST_CASE("python-can rows whose time stamp is NULL, TEXT or not finite are unreadable rows, not time 0") {
  ScratchDir dir("badts");
  const std::string path = dir.file("pycan.db");
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  REQUIRE(sqlite3_exec(db,
                       "CREATE TABLE messages (ts REAL, arbitration_id INTEGER, extended INTEGER, remote INTEGER,"
                       " error INTEGER, dlc INTEGER, data BLOB);"
                       "INSERT INTO messages VALUES (1.5, 256, 0, 0, 0, 1, x'01'), (NULL, 256, 0, 0, 0, 1, x'02'),"
                       " ('nan', 256, 0, 0, 0, 1, x'03'), (9e999, 256, 0, 0, 0, 1, x'04'), (2.5, 256, 0, 0, 0, 1, x'05');",
                       nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(db);
  MessagesReader reader(path);
  CanFrame f;
  std::vector<double> ts;
  while (reader.next(&f)) ts.push_back(f.ts_s);
  CHECK(ts == std::vector<double>{1.5, 2.5});
  CHECK(reader.bad_rows() == 3);
}

TEST_CASE("stored_end says where the data of a database ends") {
  ScratchDir dir("end");
  Store s(dir.file("end.sqlite"));
  CHECK(s.stored_end().empty());
  CanFrame f;
  f.id = 1;
  for (double t : {1.0, 2.0, 2.0}) {
    f.ts_s = t;
    s.add_frame(f);
  }
  Sample x;
  x.t_s = 1.5;
  s.add_sample(x);
  const StoredEnd e = s.stored_end();
  CHECK(e.frames == 3);
  CHECK(e.last_frame_s == 2.0);
  CHECK(e.frames_at_last == 2);
  CHECK(e.last_sample_s == 1.5);
}

// Run as root too: the reading is done as nobody in a child, in a folder under /tmp that nobody
// may enter but not write.
TEST_CASE("a WAL database in a folder that cannot be written is read read-only, as any user") {
  char templ[] = "/tmp/auger-store-rowal-XXXXXX";
  REQUIRE(mkdtemp(templ) != nullptr);
  const std::string sub = templ, path = sub + "/log.sqlite";
  {
    Store s(path);
    CanFrame f;
    f.ts_s = 1.0;
    f.id = 1;
    s.add_frame(f);
    s.close();
  }
  REQUIRE(chmod(path.c_str(), 0644) == 0);
  REQUIRE(chmod(sub.c_str(), 0555) == 0);
  const std::string what = as_unprivileged([&path]() -> std::string {
    try {
      if (summarize_store(path, 1, 1).frames != 1) return "summarize_store did not count the frame";
      MessagesReader reader(path);
      CanFrame f;
      if (!reader.next(&f)) return "MessagesReader read no frame";
      return f.id == 1 && f.ts_s == 1.0 ? "" : "MessagesReader read another frame";
    } catch (const std::exception& e) {
      return e.what();
    }
  });
  INFO("reading " << path << " as " << std::string(geteuid() == 0 ? "nobody" : "this user") << ": " << what);
  CHECK(what.empty());
  REQUIRE(chmod(sub.c_str(), 0755) == 0);
  std::error_code ec;
  std::filesystem::remove_all(sub, ec);
}

TEST_CASE("a damaged database is an error for status, not a short summary") {
  ScratchDir dir("damaged");
  const std::string path = dir.file("damaged.sqlite");
  {
    Store s(path);
    CanFrame f;
    f.id = 1;
    for (int i = 0; i < 5000; ++i) {
      f.ts_s = i;
      s.add_frame(f);
    }
    s.close();
  }
  {
    // Overwrite pages in the middle of the file with garbage.
    std::FILE* fp = std::fopen(path.c_str(), "r+b");
    REQUIRE(fp != nullptr);
    std::fseek(fp, 3 * 4096, SEEK_SET);
    const std::string junk(8192, '\x5a');
    std::fwrite(junk.data(), 1, junk.size(), fp);
    std::fclose(fp);
  }
  CHECK_THROWS_AS(summarize_store(path, 1, 1), StoreError);

  // Opening it to write (a replay or the logger) is refused, and the file stays as it was.
  auto bytes = [&path] {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string before = bytes();
  std::string refused;
  try {
    Store again(path);
  } catch (const StoreError& e) {
    refused = e.what();
  }
  CHECK(refused.find("damaged.sqlite: the database is damaged") != std::string::npos);
  CHECK(refused.find("nothing was written") != std::string::npos);
  CHECK(bytes() == before);
}
