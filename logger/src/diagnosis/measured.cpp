// Reading and writing measured records (measured.hpp): the CSV parser with file, line and field
// in its errors, the logger's SQLite tables read read-only, and the CSV writer.
#include "auger/diagnosis/measured.hpp"
#include "auger/logger/store/sqlite_read_only.hpp"
#include "auger/logger/store/store_schema.hpp"
#include "auger/number_text.hpp"

#include <sqlite3.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace auger::diagnosis {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t comma = line.find(',', pos);
    out.push_back(trim(line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos)));
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return out;
}

bool to_double(std::string_view s, double* out) {
  if (s.empty() || s.size() > 64) return false;
  char buf[72];
  std::memcpy(buf, s.data(), s.size());
  buf[s.size()] = '\0';
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(buf, &end);
  if (end != buf + s.size() || errno == ERANGE || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
  throw MeasuredError(source + ":" + std::to_string(line) + ": " + what);
}

void check_sample(const MeasuredRecord& r, const std::string& where) {
  const std::size_t i = r.size() - 1;
  if (i > 0 && r.t_s[i] < r.t_s[i - 1])
    throw MeasuredError(where + ": field 't_s' = " + format_significant(r.t_s[i], 10) +
                        " goes back in time (previous " + format_significant(r.t_s[i - 1], 10) + ")");
  if (r.n_rpm[i] < 0.0)
    throw MeasuredError(where + ": field 'n_rpm' = " + format_significant(r.n_rpm[i], 10) + " is negative");
  if (r.has_hopper_level && (r.hopper_level[i] < -0.05 || r.hopper_level[i] > 1.05))
    throw MeasuredError(where + ": field 'hopper_level' = " + format_significant(r.hopper_level[i], 10) +
                        " is outside 0..1");
}

}  // namespace

void MeasuredRecord::push(double t, double n, double P, double Q, double level, double h) {
  t_s.push_back(t);
  n_rpm.push_back(n);
  P_kW.push_back(P);
  Q_tph.push_back(Q);
  hopper_level.push_back(level);
  hours.push_back(h);
}

MeasuredRecord parse_measured_csv(std::string_view text, const std::string& source) {
  MeasuredRecord r;
  r.source = source;
  // A UTF-8 byte order mark (spreadsheet exports write one) is not part of the header.
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.remove_prefix(3);
  enum Col { kT, kN, kP, kQ, kLevel, kHours, kD, kd, ks, kCols };
  static const char* const kNames[kCols] = {"t_s", "n_rpm", "P_kW", "Q_tph", "hopper_level",
                                            "hours", "D_mm", "d_mm", "s_mm"};
  int where[kCols];
  for (int& w : where) w = -1;
  std::size_t header_fields = 0;
  bool have_header = false;
  std::size_t line_no = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    const auto fields = split(line);
    if (!have_header) {
      have_header = true;
      header_fields = fields.size();
      for (std::size_t f = 0; f < fields.size(); ++f) {
        int c = 0;
        while (c < kCols && fields[f] != kNames[c]) ++c;
        if (c == kCols) fail(source, line_no, "unknown column '" + std::string(fields[f]) + "'");
        if (where[c] >= 0) fail(source, line_no, "column '" + std::string(fields[f]) + "' appears twice");
        where[c] = static_cast<int>(f);
      }
      for (int c = kT; c <= kQ; ++c)
        if (where[c] < 0) fail(source, line_no, std::string("missing column '") + kNames[c] + "'");
      const int geometry = (where[kD] >= 0) + (where[kd] >= 0) + (where[ks] >= 0);
      if (geometry != 0 && geometry != 3)
        fail(source, line_no, "geometry columns must be all of D_mm, d_mm, s_mm or none");
      r.has_hopper_level = where[kLevel] >= 0;
      r.has_hours = where[kHours] >= 0;
      r.has_geometry = geometry == 3;
      continue;
    }
    if (fields.size() != header_fields)
      fail(source, line_no, "has " + std::to_string(fields.size()) + " fields, the header " +
                                std::to_string(header_fields));
    double v[kCols] = {};
    for (int c = 0; c < kCols; ++c) {
      if (where[c] < 0) continue;
      if (!to_double(fields[static_cast<std::size_t>(where[c])], &v[c]))
        fail(source, line_no, std::string("field '") + kNames[c] + "' = '" +
                                  std::string(fields[static_cast<std::size_t>(where[c])]) +
                                  "' is not a finite number");
    }
    // A row repeated (a CSV written twice over, an export that doubled its rows): kept once.
    if (r.size() > 0 && r.t_s.back() == v[kT] && r.n_rpm.back() == v[kN] && r.P_kW.back() == v[kP] &&
        r.Q_tph.back() == v[kQ] && r.hopper_level.back() == v[kLevel] && r.hours.back() == v[kHours]) {
      ++r.duplicates_dropped;
      continue;
    }
    if (r.has_geometry) {
      if (r.size() == 0) {
        r.D_mm = v[kD];
        r.d_mm = v[kd];
        r.s_mm = v[ks];
      } else if (v[kD] != r.D_mm || v[kd] != r.d_mm || v[ks] != r.s_mm) {
        fail(source, line_no, "the geometry changes within the record (diagnose one screw at a time)");
      }
    }
    r.push(v[kT], v[kN], v[kP], v[kQ], v[kLevel], v[kHours]);
    check_sample(r, source + ":" + std::to_string(line_no));
  }
  if (!have_header) throw MeasuredError(source + ": no header line (t_s,n_rpm,P_kW,Q_tph,...)");
  if (r.size() == 0) throw MeasuredError(source + ": no samples");
  return r;
}

namespace {

namespace schema = auger::logger::schema;
namespace samples = schema::samples;
namespace plant = schema::plant;

struct Db {
  sqlite3* db = nullptr;
  ~Db() { sqlite3_close(db); }
};
struct Stmt {
  sqlite3_stmt* stmt = nullptr;
  ~Stmt() { sqlite3_finalize(stmt); }
};

[[noreturn]] void sql_fail(const std::string& path, sqlite3* db, const std::string& what) {
  throw MeasuredError(path + ": " + what + ": " + (db ? sqlite3_errmsg(db) : "out of memory"));
}

// Whether the samples table has the column (a database of another program may lack the optional ones).
bool column_exists(sqlite3* db, const schema::Column& column) {
  Stmt st;
  const std::string query = schema::sql("SELECT name FROM pragma_table_info('", samples::kTable, "') WHERE name = ?1");
  if (sqlite3_prepare_v2(db, query.c_str(), -1, &st.stmt, nullptr) != SQLITE_OK) return false;
  sqlite3_bind_text(st.stmt, 1, column.name, -1, SQLITE_STATIC);
  return sqlite3_step(st.stmt) == SQLITE_ROW;
}

}  // namespace

MeasuredRecord read_measured_sqlite(const std::string& path) {
  MeasuredRecord r;
  r.source = path;
  Db db;
  if (auger::logger::open_sqlite_read_only(path, &db.db) != SQLITE_OK)
    sql_fail(path, db.db, "cannot open the database");
  {
    Stmt st;
    const std::string query = schema::sql("SELECT ", plant::kKey, ", ", plant::kValue, " FROM ", plant::kTable);
    if (sqlite3_prepare_v2(db.db, query.c_str(), -1, &st.stmt, nullptr) == SQLITE_OK) {
      double geometry[3] = {0.0, 0.0, 0.0};
      int found = 0;
      int rc = SQLITE_ROW;
      while ((rc = sqlite3_step(st.stmt)) == SQLITE_ROW) {
        const auto* key = reinterpret_cast<const char*>(sqlite3_column_text(st.stmt, 0));
        const auto* value = reinterpret_cast<const char*>(sqlite3_column_text(st.stmt, 1));
        if (key == nullptr || value == nullptr) continue;
        static const char* const kKeys[3] = {plant::kOuterDiameter, plant::kShaftDiameter, plant::kPitch};
        for (int g = 0; g < 3; ++g) {
          if (std::strcmp(key, kKeys[g]) != 0) continue;
          if (!to_double(trim(value), &geometry[g]))
            throw MeasuredError(path + ": table " + plant::kTable.name + ", key '" + key + "' = '" + value +
                                "' is not a number");
          ++found;
        }
        if (std::strcmp(key, plant::kModelTable) == 0) r.model_hint = value;
      }
      if (rc != SQLITE_DONE) sql_fail(path, db.db, std::string("reading table ") + plant::kTable.name);
      if (found == 3) {
        r.has_geometry = true;
        r.D_mm = geometry[0];
        r.d_mm = geometry[1];
        r.s_mm = geometry[2];
      }
    }
  }
  r.has_hopper_level = column_exists(db.db, samples::kHopperLevel);
  r.has_hours = column_exists(db.db, samples::kHours);
  // The columns read, in the order of v[] below; an optional column the table lacks reads as NULL.
  static constexpr schema::Column kRead[6] = {samples::kT, samples::kN,           samples::kP,
                                              samples::kQ, samples::kHopperLevel, samples::kHours};
  const std::string table = samples::kTable.name;
  std::string sql = "SELECT ";
  for (int c = 0; c < 6; ++c) {
    const bool present = c < 4 || (c == 4 ? r.has_hopper_level : r.has_hours);
    sql += std::string(c > 0 ? ", " : "") + (present ? kRead[c].name : "NULL");
  }
  sql += schema::sql(" FROM ", samples::kTable, " WHERE ", samples::kN, " IS NOT NULL AND ", samples::kP, " IS NOT NULL AND ",
                     samples::kQ, " IS NOT NULL ORDER BY ", samples::kT);
  Stmt st;
  if (sqlite3_prepare_v2(db.db, sql.c_str(), -1, &st.stmt, nullptr) != SQLITE_OK)
    sql_fail(path, db.db,
             schema::sql("table ", samples::kTable, " (", samples::kT, ", ", samples::kN, ", ", samples::kP, ", ", samples::kQ,
                         ", ...) cannot be read"));
  int rc = SQLITE_ROW;
  std::size_t row = 0;
  bool any_level = false;  // a logger without a level signal writes NULL in every row
  while ((rc = sqlite3_step(st.stmt)) == SQLITE_ROW) {
    ++row;
    double v[6];
    for (int c = 0; c < 6; ++c) {
      // Only numbers: sqlite3_column_double would read TEXT ('fast', 'nan') and a NULL time as 0.
      // A NULL hopper level or hours is a missing signal and reads as 0 (as the logger writes it).
      const int type = sqlite3_column_type(st.stmt, c);
      const bool nullable = c >= 4;
      if (type == SQLITE_NULL && nullable) {
        v[c] = 0.0;
        continue;
      }
      if (type != SQLITE_INTEGER && type != SQLITE_FLOAT) {
        const char* text = reinterpret_cast<const char*>(sqlite3_column_text(st.stmt, c));
        throw MeasuredError(path + ": table " + table + ", row " + std::to_string(row) + ", column '" + kRead[c].name + "': " +
                            (type == SQLITE_NULL ? std::string("NULL") : "'" + std::string(text ? text : "") + "'") +
                            " is not a number");
      }
      v[c] = sqlite3_column_double(st.stmt, c);
      any_level = any_level || c == 4;
      if (!std::isfinite(v[c])) {
        throw MeasuredError(path + ": table " + table + ", row " + std::to_string(row) + ", column '" + kRead[c].name +
                            "' is not finite");
      }
    }
    // The same sample twice (a log replayed twice into one database): kept once.
    if (r.size() > 0 && r.t_s.back() == v[0] && r.n_rpm.back() == v[1] && r.P_kW.back() == v[2] &&
        r.Q_tph.back() == v[3] && r.hopper_level.back() == v[4] && r.hours.back() == v[5]) {
      ++r.duplicates_dropped;
      continue;
    }
    r.push(v[0], v[1], v[2], v[3], v[4], v[5]);
    check_sample(r, path + ": table " + table + ", row " + std::to_string(row));
  }
  if (rc != SQLITE_DONE) sql_fail(path, db.db, "reading table " + table);
  if (r.size() == 0) throw MeasuredError(path + ": table " + table + " holds no complete sample");
  // No level in any row: a plant without a level sensor (auger::set_hopper_level's rule).
  r.has_hopper_level = r.has_hopper_level && any_level;
  return r;
}

MeasuredRecord load_measured(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeasuredError(path + ": cannot open the measured record");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  static const char kSqliteMagic[] = "SQLite format 3";  // 16 bytes with the NUL
  if (text.size() >= 16 && std::memcmp(text.data(), kSqliteMagic, 16) == 0) return read_measured_sqlite(path);
  return parse_measured_csv(text, path);
}

std::string format_measured_csv(const MeasuredRecord& r) {
  std::string out = "t_s,n_rpm,P_kW,Q_tph";
  if (r.has_hopper_level) out += ",hopper_level";
  if (r.has_hours) out += ",hours";
  if (r.has_geometry) out += ",D_mm,d_mm,s_mm";
  out += "\n";
  const std::string geometry = "," + format_significant(r.D_mm, 10) + "," + format_significant(r.d_mm, 10) + "," +
                               format_significant(r.s_mm, 10);
  char buf[160];
  out.reserve(r.size() * 64);
  for (std::size_t i = 0; i < r.size(); ++i) {
    int n = std::snprintf(buf, sizeof buf, "%.10g,%.6g,%.6g,%.6g", r.t_s[i], r.n_rpm[i], r.P_kW[i], r.Q_tph[i]);
    out.append(buf, static_cast<std::size_t>(n));
    if (r.has_hopper_level) {
      n = std::snprintf(buf, sizeof buf, ",%.5g", r.hopper_level[i]);
      out.append(buf, static_cast<std::size_t>(n));
    }
    if (r.has_hours) {
      n = std::snprintf(buf, sizeof buf, ",%.8g", r.hours[i]);
      out.append(buf, static_cast<std::size_t>(n));
    }
    if (r.has_geometry) out += geometry;
    out += '\n';
  }
  return out;
}

void save_measured_csv(const MeasuredRecord& record, const std::string& path) {
  const std::string text = format_measured_csv(record);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw MeasuredError(path + ": cannot write the measured record");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw MeasuredError(path + ": write failed");
}

}  // namespace auger::diagnosis
