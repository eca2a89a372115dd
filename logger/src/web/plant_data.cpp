// The plant page's read-only queries over a logger database (see plant_data.hpp).
#include "auger/logger/web/plant_data.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "auger/estimator/table.hpp"
#include "auger/logger/store/store.hpp"
#include "auger/logger/store/store_schema.hpp"
#include "auger/logger/web/downsample.hpp"

namespace auger::logger::web {

// The tables and columns (store_schema.hpp).
namespace messages = schema::messages;
namespace samples = schema::samples;
namespace events = schema::events;
namespace plant = schema::plant;
using schema::all_columns;
using schema::column_at;
using schema::sql;

const char* const kServedSeries[] = {samples::kN.name,      samples::kNSuggested.name, samples::kQ.name,
                                     samples::kQPred.name,  samples::kP.name,          samples::kPPred.name,
                                     samples::kQResid.name, samples::kPResid.name,     samples::kHopperLevel.name};
const std::size_t kServedSeriesCount = sizeof kServedSeries / sizeof kServedSeries[0];

namespace {

using Json = nlohmann::json;

constexpr std::size_t kPollRowLimit = 5000;  // rows per poll and table: bounds one SSE message

// A short number: 6 significant digits for values, milliseconds for times.
void append_number(std::string* out, double v, const char* format) {
  if (!std::isfinite(v)) {
    *out += "null";
    return;
  }
  char buf[40];
  const int n = std::snprintf(buf, sizeof buf, format, v);
  out->append(buf, static_cast<std::size_t>(n));
}

std::string json_string(const std::string& s) { return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace); }

double column_real(sqlite3_stmt* stmt, int index) {
  return sqlite3_column_type(stmt, index) == SQLITE_NULL ? std::nan("") : sqlite3_column_double(stmt, index);
}

std::string column_text(sqlite3_stmt* stmt, int index) {
  const unsigned char* t = sqlite3_column_text(stmt, index);
  return t == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(t));
}

// Finalizes on scope exit.
struct Statement {
  sqlite3_stmt* stmt = nullptr;
  ~Statement() { sqlite3_finalize(stmt); }
};

// The position of an events column in a SELECT of all_columns(events::kTable), checked at compile time.
template <const schema::Column& C>
constexpr int event_col() { return column_at<events::kTable, C>(); }

double steady_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// "... error counters tx=12 rx=0 ..." -> 12, 0.
bool parse_error_counters(const std::string& detail, int* tx, int* rx) {
  const std::size_t p = detail.find("error counters tx=");
  if (p == std::string::npos) return false;
  return std::sscanf(detail.c_str() + p, "error counters tx=%d rx=%d", tx, rx) == 2;
}

}  // namespace

struct PlantData::Impl {
  std::string path;
  PlantDataOptions options;
  sqlite3* db = nullptr;
  std::int64_t last_sample_rowid = -1, last_event_rowid = -1;  // -1: not polled yet
  // Incremental frame counts (rowids only grow; retention removes the oldest rows).
  std::int64_t counted_rowid = 0;
  std::uint64_t frames_counted = 0, error_frames_counted = 0;
  std::int64_t span_rowid = 0, span_min_rowid = -1;  // sample_span() has seen rows up to span_rowid
  double span_first = std::nan(""), span_last = std::nan("");
  std::string status_cache;
  std::string status_cache_live;
  double status_cached_at = -1e300;
  // The table's provenance, read once per table path.
  std::string table_cache_path;
  Json table_cache;

  [[noreturn]] void fail(const std::string& what) {
    throw StoreError(path + ": " + what + ": " + sqlite3_errmsg(db));
  }

  void prepare(const std::string& sql, Statement* s) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s->stmt, nullptr) != SQLITE_OK) fail("cannot prepare " + sql);
  }

  bool has_table(const schema::Table& table) {
    Statement s;
    prepare("SELECT 1 FROM sqlite_master WHERE type='table' AND name=?1", &s);
    sqlite3_bind_text(s.stmt, 1, table.name, -1, SQLITE_STATIC);
    return sqlite3_step(s.stmt) == SQLITE_ROW;
  }

  double scalar(const std::string& sql) {
    Statement s;
    prepare(sql, &s);
    const int rc = sqlite3_step(s.stmt);
    if (rc == SQLITE_ROW) return column_real(s.stmt, 0);
    if (rc != SQLITE_DONE) fail(sql);
    return std::nan("");
  }

  std::map<std::string, std::string> plant_keys() {
    std::map<std::string, std::string> out;
    if (!has_table(plant::kTable)) return out;
    Statement s;
    prepare(sql("SELECT ", plant::kKey, ", ", plant::kValue, " FROM ", plant::kTable, " ORDER BY ", plant::kKey), &s);
    while (sqlite3_step(s.stmt) == SQLITE_ROW) out[column_text(s.stmt, 0)] = column_text(s.stmt, 1);
    return out;
  }

  // The earliest and latest sample time, kept up to date over the rows added since the last
  // call (a full scan only when retention has removed rows, i.e. the smallest rowid moved).
  void sample_span(double* first, double* last) {
    const auto min_rowid = static_cast<std::int64_t>(scalar(sql("SELECT COALESCE(MIN(rowid), 0) FROM ", samples::kTable)));
    if (min_rowid != span_min_rowid) {
      span_min_rowid = min_rowid;
      span_rowid = 0;
      span_first = span_last = std::nan("");
    }
    Statement s;
    prepare(sql("SELECT MIN(", samples::kT, "), MAX(", samples::kT, "), MAX(rowid) FROM ", samples::kTable, " WHERE rowid > ?1"), &s);
    sqlite3_bind_int64(s.stmt, 1, span_rowid);
    if (sqlite3_step(s.stmt) == SQLITE_ROW && sqlite3_column_type(s.stmt, 2) != SQLITE_NULL) {
      const double lo = column_real(s.stmt, 0), hi = column_real(s.stmt, 1);
      span_first = std::isfinite(span_first) ? std::min(span_first, lo) : lo;
      span_last = std::isfinite(span_last) ? std::max(span_last, hi) : hi;
      span_rowid = sqlite3_column_int64(s.stmt, 2);
    }
    *first = span_first;
    *last = span_last;
  }

  Json table_provenance(const std::string& table_path) {
    if (table_path == table_cache_path && !table_cache.is_null()) return table_cache;
    Json t = Json::object();
    t["path"] = table_path;
    if (table_path.empty()) {
      t["error"] = "the database names no table";
    } else {
      try {
        const Table table = load_table(table_path);
        Json meta = Json::object();
        for (const auto& [k, v] : table.metadata) {
          if (!meta.contains(k)) meta[k] = v;
        }
        t["provenance"] = meta;
        Json axes = Json::array();
        for (const TableAxis& a : table.axes) {
          axes.push_back({{"name", a.name}, {"from", a.values.front()}, {"to", a.values.back()}, {"points", a.values.size()}});
        }
        t["axes"] = axes;
      } catch (const std::exception& e) {
        t["error"] = e.what();
      }
    }
    table_cache_path = table_path;
    table_cache = t;
    return t;
  }

  Json diagnosis(const std::map<std::string, std::string>& keys) {
    std::string p = options.diagnosis_path;
    if (p.empty()) {
      const auto it = keys.find(plant::kDiagnosis);
      if (it != keys.end()) p = it->second;
    }
    if (p.empty()) return nullptr;
    std::ifstream in(p);
    if (!in) return Json{{"path", p}, {"error", "cannot read the diagnosis file"}};
    try {
      Json d = Json::parse(in);
      Json out = Json::object();
      out["path"] = p;
      for (const char* k : {"cause", "effects", "fit", "holdout", "separating_test", "extended_model", "excluded"}) {
        if (d.contains(k)) out[k] = d[k];
      }
      return out;
    } catch (const std::exception& e) {
      return Json{{"path", p}, {"error", std::string("not a diagnosis result: ") + e.what()}};
    }
  }

  Json bus_statistics() {
    Json bus = Json::object();
    if (!has_table(messages::kTable)) return bus;
    {
      Statement s;
      prepare(sql("SELECT COUNT(*), COALESCE(SUM(", messages::kError, " != 0), 0), COALESCE(MAX(rowid), ?1) FROM ", messages::kTable,
                  " WHERE rowid > ?1"),
              &s);
      sqlite3_bind_int64(s.stmt, 1, counted_rowid);
      if (sqlite3_step(s.stmt) == SQLITE_ROW) {
        frames_counted += static_cast<std::uint64_t>(sqlite3_column_int64(s.stmt, 0));
        error_frames_counted += static_cast<std::uint64_t>(sqlite3_column_int64(s.stmt, 1));
        counted_rowid = sqlite3_column_int64(s.stmt, 2);
      }
    }
    bus["frames"] = frames_counted;
    bus["error_frames"] = error_frames_counted;
    // Frames per second of bus time over the latest 2000 frames (or all, when fewer), by rowid:
    // rowid order is arrival order, and a rowid lookup costs nothing however long the table.
    {
      Statement s;
      prepare(sql("SELECT ", messages::kTs, ", rowid FROM ", messages::kTable, " WHERE rowid >= MAX(?1 - 2000, (SELECT MIN(rowid) FROM ",
                  messages::kTable, ")) ORDER BY rowid LIMIT 1"),
              &s);
      sqlite3_bind_int64(s.stmt, 1, counted_rowid);
      double rate = std::nan("");
      const double newest = scalar(sql("SELECT ", messages::kTs, " FROM ", messages::kTable, " ORDER BY rowid DESC LIMIT 1"));
      if (sqlite3_step(s.stmt) == SQLITE_ROW) {
        const double older = column_real(s.stmt, 0);
        const double frames = static_cast<double>(counted_rowid - sqlite3_column_int64(s.stmt, 1));
        if (std::isfinite(newest) && std::isfinite(older) && newest > older && frames > 0) rate = frames / (newest - older);
      }
      bus["frames_per_s"] = rate;
      bus["last_frame_t_s"] = newest;
    }
    if (has_table(events::kTable)) {
      Json kinds = Json::object();
      std::uint64_t dropped = 0;
      Statement s;
      prepare(sql("SELECT ", events::kKind, ", COUNT(*) FROM ", events::kTable, " GROUP BY ", events::kKind, " ORDER BY ", events::kKind), &s);
      while (sqlite3_step(s.stmt) == SQLITE_ROW) kinds[column_text(s.stmt, 0)] = sqlite3_column_int64(s.stmt, 1);
      bus["events_by_kind"] = kinds;
      Statement d;
      prepare(sql("SELECT ", events::kDetail, " FROM ", events::kTable, " WHERE ", events::kKind, " = 'rx_overflow'"), &d);
      while (sqlite3_step(d.stmt) == SQLITE_ROW) {
        unsigned long long n = 0;
        if (std::sscanf(column_text(d.stmt, 0).c_str(), "the kernel dropped %llu", &n) == 1) dropped += n;
      }
      bus["frames_dropped"] = dropped;
      Statement c;
      prepare(sql("SELECT ", all_columns(events::kTable), " FROM ", events::kTable, " WHERE ", events::kDetail,
                  " LIKE '%error counters tx=%' ORDER BY rowid DESC LIMIT 1"),
              &c);
      if (sqlite3_step(c.stmt) == SQLITE_ROW) {
        int tx = 0, rx = 0;
        if (parse_error_counters(column_text(c.stmt, event_col<events::kDetail>()), &tx, &rx)) {
          bus["error_counters"] = {{"tx", tx},
                                   {"rx", rx},
                                   {"t_s", column_real(c.stmt, event_col<events::kT>())},
                                   {"kind", column_text(c.stmt, event_col<events::kKind>())}};
        }
      }
      Statement state;
      prepare(sql("SELECT ", events::kT, ", ", events::kKind, " FROM ", events::kTable, " WHERE ", events::kKind,
                  " IN ('bus_off', 'error_passive', 'error_warning', 'error_active', 'restart') ORDER BY rowid DESC LIMIT 1"),
              &state);
      if (sqlite3_step(state.stmt) == SQLITE_ROW) {
        bus["state"] = {{"t_s", column_real(state.stmt, 0)}, {"kind", column_text(state.stmt, 1)}};
      }
    }
    return bus;
  }

  // One row of a SELECT of all_columns(samples::kTable), by column name.
  Json sample_row_json(sqlite3_stmt* s) {
    Json row = Json::object();
    for (std::size_t i = 0; i < samples::kTable.count; ++i) row[samples::kColumns[i].name] = column_real(s, static_cast<int>(i));
    return row;
  }
};

PlantData::PlantData(const std::string& db_path, const PlantDataOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = db_path;
  m.options = options;
  if (access(db_path.c_str(), R_OK) != 0) {
    throw StoreError(db_path + ": cannot read database: " + std::strerror(errno));
  }
  const int rc = sqlite3_open_v2(db_path.c_str(), &m.db, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string why = m.db != nullptr ? sqlite3_errmsg(m.db) : sqlite3_errstr(rc);
    sqlite3_close(m.db);
    m.db = nullptr;
    throw StoreError(db_path + ": cannot open database read-only: " + why);
  }
  sqlite3_busy_timeout(m.db, 2000);
  try {
    if (!m.has_table(samples::kTable) || !m.has_table(events::kTable)) {
      throw StoreError(db_path + ": no " + samples::kTable.name + " or " + events::kTable.name + " table: not a logger database");
    }
  } catch (...) {
    sqlite3_close(m.db);
    m.db = nullptr;
    throw;
  }
}

PlantData::~PlantData() { sqlite3_close(impl_->db); }

std::string PlantData::samples_json(const RangeQuery& range) {
  Impl& m = *impl_;
  double first = 0.0, last = 0.0;
  m.sample_span(&first, &last);
  const double from = std::isfinite(range.from_s) ? range.from_s : first;
  const double to = std::isfinite(range.to_s) ? range.to_s : last;
  std::vector<double> t;
  std::vector<std::vector<double>> cols(kServedSeriesCount);
  if (std::isfinite(from) && std::isfinite(to)) {
    std::string query = sql("SELECT ", samples::kT);
    for (std::size_t c = 0; c < kServedSeriesCount; ++c) query += std::string(", ") + kServedSeries[c];
    // Rowid order, not ORDER BY t_s: the table has no index on t_s and sorting a day of rows in
    // SQLite costs seconds; the monitor appends in time order, so rowid order is nearly always
    // time order already, and is checked below.
    query += sql(" FROM ", samples::kTable, " WHERE ", samples::kT, " >= ?1 AND ", samples::kT, " <= ?2 ORDER BY rowid");
    Statement s;
    m.prepare(query, &s);
    sqlite3_bind_double(s.stmt, 1, from);
    sqlite3_bind_double(s.stmt, 2, to);
    int rc;
    while ((rc = sqlite3_step(s.stmt)) == SQLITE_ROW) {
      t.push_back(sqlite3_column_double(s.stmt, 0));
      for (std::size_t c = 0; c < kServedSeriesCount; ++c) cols[c].push_back(column_real(s.stmt, static_cast<int>(c + 1)));
    }
    if (rc != SQLITE_DONE) m.fail("cannot read samples");
    if (!std::is_sorted(t.begin(), t.end())) {
      // Rows out of time order (e.g. an older log replayed into the same file): sort here.
      std::vector<std::size_t> order(t.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&t](std::size_t a, std::size_t b) { return t[a] < t[b]; });
      auto permute = [&order](std::vector<double>* v) {
        std::vector<double> sorted(v->size());
        for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = (*v)[order[i]];
        v->swap(sorted);
      };
      permute(&t);
      for (std::vector<double>& c : cols) permute(&c);
    }
  }
  const double t0 = std::isfinite(from) ? from : 0.0;
  std::string out = "{\"from_s\":";
  append_number(&out, from, "%.3f");
  out += ",\"to_s\":";
  append_number(&out, to, "%.3f");
  out += ",\"first_t_s\":";
  append_number(&out, first, "%.3f");
  out += ",\"last_t_s\":";
  append_number(&out, last, "%.3f");
  out += ",\"rows\":" + std::to_string(t.size()) + ",\"max_points\":" + std::to_string(range.max_points);
  out += ",\"bucket_s\":";
  const std::size_t buckets = range.max_points / 2;
  append_number(&out, t.size() > range.max_points && buckets > 0 ? (to - from) / static_cast<double>(buckets) : 0.0, "%.6g");
  out += ",\"t0_s\":";
  append_number(&out, t0, "%.3f");
  out += ",\"series\":{";
  for (std::size_t c = 0; c < kServedSeriesCount; ++c) {
    const std::vector<SeriesPoint> pts =
        std::isfinite(from) ? downsample_minmax(t, cols[c], from, to, range.max_points) : std::vector<SeriesPoint>{};
    if (c > 0) out += ',';
    out += '"';
    out += kServedSeries[c];
    out += "\":{\"points\":" + std::to_string(finite_points(pts)) + ",\"t\":[";
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (i > 0) out += ',';
      append_number(&out, pts[i].t_s - t0, "%.3f");
    }
    out += "],\"v\":[";
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (i > 0) out += ',';
      append_number(&out, pts[i].v, "%.6g");
    }
    out += "]}";
  }
  out += "}}";
  return out;
}

std::string PlantData::events_json(const RangeQuery& range) {
  Impl& m = *impl_;
  Statement s;
  m.prepare(sql("SELECT ", all_columns(events::kTable), " FROM ", events::kTable, " WHERE ", events::kT, " >= ?1 AND ", events::kT,
                " <= ?2 ORDER BY rowid DESC LIMIT ?3"),
            &s);
  sqlite3_bind_double(s.stmt, 1, std::isfinite(range.from_s) ? range.from_s : -1e300);
  sqlite3_bind_double(s.stmt, 2, std::isfinite(range.to_s) ? range.to_s : 1e300);
  sqlite3_bind_int64(s.stmt, 3, static_cast<sqlite3_int64>(range.limit) + 1);
  std::vector<std::string> rows;
  int rc;
  while ((rc = sqlite3_step(s.stmt)) == SQLITE_ROW) {
    std::string e = "{\"t_s\":";
    append_number(&e, column_real(s.stmt, event_col<events::kT>()), "%.3f");
    e += ",\"kind\":" + json_string(column_text(s.stmt, event_col<events::kKind>())) +
         ",\"detail\":" + json_string(column_text(s.stmt, event_col<events::kDetail>())) + "}";
    rows.push_back(std::move(e));
  }
  if (rc != SQLITE_DONE) m.fail("cannot read events");
  const bool truncated = rows.size() > range.limit;
  if (truncated) rows.pop_back();
  std::string out = "{\"truncated\":";
  out += truncated ? "true" : "false";
  out += ",\"events\":[";
  for (std::size_t i = rows.size(); i-- > 0;) {
    out += rows[i];
    if (i > 0) out += ',';
  }
  out += "]}";
  return out;
}

std::string PlantData::status_json(const std::string& live_json) {
  Impl& m = *impl_;
  const double now = steady_now_s();
  if (!m.status_cache.empty() && now - m.status_cached_at < m.options.status_cache_s && live_json == m.status_cache_live) {
    return m.status_cache;
  }
  Json st = Json::object();
  const auto keys = m.plant_keys();
  Json plant = Json::object();
  for (const auto& [k, v] : keys) plant[k] = v;
  st["plant"] = plant;
  auto key_number = [&keys](const char* k) -> Json {
    const auto it = keys.find(k);
    if (it == keys.end()) return nullptr;
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    return end != it->second.c_str() && std::isfinite(v) ? Json(v) : Json(nullptr);
  };
  st["bands"] = {{plant::kFlowBand, key_number(plant::kFlowBand)}, {plant::kPowerBand, key_number(plant::kPowerBand)}};
  const auto table_it = keys.find(plant::kModelTable);
  st["table"] = m.table_provenance(!m.options.table_path.empty() ? m.options.table_path
                                                                  : (table_it == keys.end() ? std::string() : table_it->second));
  double first = 0.0, last = 0.0;
  m.sample_span(&first, &last);
  st["span"] = {{"first_t_s", first}, {"last_t_s", last},
                {"samples", m.scalar(sql("SELECT COALESCE(MAX(rowid), 0) - COALESCE(MIN(rowid), 1) + 1 FROM ", samples::kTable))}};
  {
    Statement s;
    m.prepare(sql("SELECT ", all_columns(samples::kTable), " FROM ", samples::kTable, " ORDER BY rowid DESC LIMIT 1"), &s);
    st["latest_sample"] = sqlite3_step(s.stmt) == SQLITE_ROW ? m.sample_row_json(s.stmt) : Json(nullptr);
    Statement g;
    m.prepare(sql("SELECT ", samples::kT, ", ", samples::kNSuggested, " FROM ", samples::kTable, " WHERE ", samples::kNSuggested,
                  " IS NOT NULL ORDER BY rowid DESC LIMIT 1"),
              &g);
    // The page's JSON names (t_s, n_rpm), not the columns'.
    st["suggested_speed"] = sqlite3_step(g.stmt) == SQLITE_ROW
                                ? Json{{"t_s", column_real(g.stmt, 0)}, {"n_rpm", column_real(g.stmt, 1)}}
                                : Json(nullptr);
    Statement e;
    m.prepare(sql("SELECT ", all_columns(events::kTable), " FROM ", events::kTable, " ORDER BY rowid DESC LIMIT 1"), &e);
    st["latest_event"] = sqlite3_step(e.stmt) == SQLITE_ROW
                             ? Json{{"t_s", column_real(e.stmt, event_col<events::kT>())},
                                    {"kind", column_text(e.stmt, event_col<events::kKind>())},
                                    {"detail", column_text(e.stmt, event_col<events::kDetail>())}}
                             : Json(nullptr);
  }
  st["diagnosis"] = m.diagnosis(keys);
  Json bus = m.bus_statistics();
  if (!live_json.empty()) bus["live"] = Json::parse(live_json, nullptr, false);
  st["bus"] = bus;
  st["series"] = Json::array();
  for (std::size_t c = 0; c < kServedSeriesCount; ++c) st["series"].push_back(kServedSeries[c]);
  m.status_cache = st.dump(-1, ' ', false, Json::error_handler_t::replace);
  m.status_cache_live = live_json;
  m.status_cached_at = now;
  return m.status_cache;
}

PlantUpdate PlantData::poll() {
  Impl& m = *impl_;
  PlantUpdate u;
  if (m.last_sample_rowid < 0) {
    m.last_sample_rowid = static_cast<std::int64_t>(m.scalar(sql("SELECT COALESCE(MAX(rowid), 0) FROM ", samples::kTable)));
    m.last_event_rowid = static_cast<std::int64_t>(m.scalar(sql("SELECT COALESCE(MAX(rowid), 0) FROM ", events::kTable)));
    return u;
  }
  {
    std::string query = sql("SELECT rowid, ", samples::kT);
    for (std::size_t c = 0; c < kServedSeriesCount; ++c) query += std::string(", ") + kServedSeries[c];
    query += sql(" FROM ", samples::kTable, " WHERE rowid > ?1 ORDER BY rowid LIMIT ?2");
    Statement s;
    m.prepare(query, &s);
    sqlite3_bind_int64(s.stmt, 1, m.last_sample_rowid);
    sqlite3_bind_int64(s.stmt, 2, static_cast<sqlite3_int64>(kPollRowLimit));
    std::string rows;
    while (sqlite3_step(s.stmt) == SQLITE_ROW) {
      m.last_sample_rowid = sqlite3_column_int64(s.stmt, 0);
      rows += rows.empty() ? "[" : ",[";
      append_number(&rows, sqlite3_column_double(s.stmt, 1), "%.3f");
      for (std::size_t c = 0; c < kServedSeriesCount; ++c) {
        rows += ',';
        append_number(&rows, column_real(s.stmt, static_cast<int>(c + 2)), "%.6g");
      }
      rows += ']';
    }
    if (!rows.empty()) {
      u.samples_json = "{\"columns\":[\"t_s\"";
      for (std::size_t c = 0; c < kServedSeriesCount; ++c) u.samples_json += std::string(",\"") + kServedSeries[c] + '"';
      u.samples_json += "],\"rows\":[" + rows + "]}";
    }
  }
  {
    Statement s;
    m.prepare(sql("SELECT rowid, ", all_columns(events::kTable), " FROM ", events::kTable, " WHERE rowid > ?1 ORDER BY rowid LIMIT ?2"), &s);
    sqlite3_bind_int64(s.stmt, 1, m.last_event_rowid);
    sqlite3_bind_int64(s.stmt, 2, static_cast<sqlite3_int64>(kPollRowLimit));
    std::string rows;
    while (sqlite3_step(s.stmt) == SQLITE_ROW) {
      m.last_event_rowid = sqlite3_column_int64(s.stmt, 0);
      if (!rows.empty()) rows += ',';
      rows += "{\"t_s\":";
      append_number(&rows, column_real(s.stmt, 1 + event_col<events::kT>()), "%.3f");
      rows += ",\"kind\":" + json_string(column_text(s.stmt, 1 + event_col<events::kKind>())) +
              ",\"detail\":" + json_string(column_text(s.stmt, 1 + event_col<events::kDetail>())) + "}";
    }
    if (!rows.empty()) u.events_json = "{\"events\":[" + rows + "]}";
  }
  return u;
}

}  // namespace auger::logger::web
