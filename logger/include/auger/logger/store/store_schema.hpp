#pragma once
/// The logger database's schema in one place: table and column names, column order and types,
/// the CREATE statements and the plant keys that other code reads. The store writes with it;
/// every reader (`auger status`, the plant page, `auger diagnose --measured DB`, the benches)
/// names tables and columns through it. Header-only, like sqlite_read_only.hpp: the diagnosis
/// includes it without linking the logger.
///
/// The file format is a contract with other tools (python-can reads `messages`; scripts read
/// `samples`): a name, type or order changed here changes every file written from then on, and
/// needs a new kStoreSchemaVersion (store.hpp) and docs/logger.md.
#include <cstddef>
#include <string>

namespace auger::logger::schema {

/// One column: its name and its declaration in CREATE TABLE.
struct Column {
  const char* name;
  const char* type;
};

/// One table: its name and its columns in their order in the file.
struct Table {
  const char* name;
  const Column* columns;
  std::size_t count;
};

/// Raw frames, python-can's SqliteWriter table (its names and order: python-can reads our logs).
namespace messages {
inline constexpr Column kTs{"ts", "REAL"};
inline constexpr Column kArbitrationId{"arbitration_id", "INTEGER"};
inline constexpr Column kExtended{"extended", "INTEGER"};
inline constexpr Column kRemote{"remote", "INTEGER"};
inline constexpr Column kError{"error", "INTEGER"};
inline constexpr Column kDlc{"dlc", "INTEGER"};
inline constexpr Column kData{"data", "BLOB"};
inline constexpr Column kColumns[] = {kTs, kArbitrationId, kExtended, kRemote, kError, kDlc, kData};
inline constexpr Table kTable{"messages", kColumns, sizeof kColumns / sizeof kColumns[0]};
}  // namespace messages

/// Decoded samples, one per sample period, with prediction, residual and suggested speed.
/// Every column but t_s may be NULL (a signal not seen, no plant model).
namespace samples {
inline constexpr Column kT{"t_s", "REAL NOT NULL"};
inline constexpr Column kN{"n_rpm", "REAL"};
inline constexpr Column kP{"P_kW", "REAL"};
inline constexpr Column kQ{"Q_tph", "REAL"};
inline constexpr Column kHopperLevel{"hopper_level", "REAL"};
inline constexpr Column kHours{"hours", "REAL"};
inline constexpr Column kQPred{"Q_pred_tph", "REAL"};
inline constexpr Column kPPred{"P_pred_kW", "REAL"};
inline constexpr Column kQResid{"Q_resid_tph", "REAL"};
inline constexpr Column kPResid{"P_resid_kW", "REAL"};
inline constexpr Column kNSuggested{"n_suggested_rpm", "REAL"};
inline constexpr Column kColumns[] = {kT, kN, kP, kQ, kHopperLevel, kHours, kQPred, kPPred, kQResid, kPResid, kNSuggested};
inline constexpr Table kTable{"samples", kColumns, sizeof kColumns / sizeof kColumns[0]};
}  // namespace samples

/// Bus errors and states, restarts, configuration, residual band alarms.
namespace events {
inline constexpr Column kT{"t_s", "REAL"};
inline constexpr Column kKind{"kind", "TEXT"};
inline constexpr Column kDetail{"detail", "TEXT"};
inline constexpr Column kColumns[] = {kT, kKind, kDetail};
inline constexpr Table kTable{"events", kColumns, sizeof kColumns / sizeof kColumns[0]};
}  // namespace events

/// Key/value facts about the plant the data came from.
namespace plant {
inline constexpr Column kKey{"key", "TEXT PRIMARY KEY"};
inline constexpr Column kValue{"value", "TEXT"};
inline constexpr Column kColumns[] = {kKey, kValue};
inline constexpr Table kTable{"plant", kColumns, sizeof kColumns / sizeof kColumns[0]};
// Keys read by code other than their writer (replay.cpp's write_plant_keys, the logger bench).
inline constexpr const char* kOuterDiameter = "D_mm";
inline constexpr const char* kShaftDiameter = "d_mm";
inline constexpr const char* kPitch = "s_mm";
inline constexpr const char* kModelTable = "table";      ///< path of the table the predictions came from
inline constexpr const char* kDiagnosis = "diagnosis";   ///< path of a diagnosis result (the plant page)
inline constexpr const char* kFlowBand = "Q_band_tph";
inline constexpr const char* kPowerBand = "P_band_kW";
inline constexpr const char* kWrittenBy = "written_by";  ///< "logger-bench" on its scratch files
}  // namespace plant

/// The tables in the order the store creates them.
inline constexpr Table kTables[] = {messages::kTable, samples::kTable, events::kTable, plant::kTable};

/// Position of a column in its table: its index in a SELECT of all_columns(), one less than its
/// INSERT parameter; -1 when the table has no column of that name. Readers that take columns by
/// position check theirs with it at compile time (static_assert), so a reorder here cannot
/// silently shift them.
constexpr int column_index(const Table& t, const Column& c) {
  for (std::size_t i = 0; i < t.count; ++i) {
    const char* a = t.columns[i].name;
    const char* b = c.name;
    while (*a != '\0' && *a == *b) ++a, ++b;
    if (*a == *b) return static_cast<int>(i);
  }
  return -1;
}

/// column_index checked at compile time: column_at<samples::kTable, samples::kN>() is 1, and a
/// column the table lacks does not compile.
template <const Table& T, const Column& C>
constexpr int column_at() {
  constexpr int i = column_index(T, C);
  static_assert(i >= 0, "the table has no such column");
  return i;
}

/// "t_s, kind, detail": every column of the table in its order.
inline std::string all_columns(const Table& t) {
  std::string out;
  for (std::size_t i = 0; i < t.count; ++i) {
    if (i > 0) out += ", ";
    out += t.columns[i].name;
  }
  return out;
}

/// "CREATE TABLE IF NOT EXISTS events (t_s REAL, kind TEXT, detail TEXT);"
inline std::string create_table(const Table& t) {
  std::string out = std::string("CREATE TABLE IF NOT EXISTS ") + t.name + " (";
  for (std::size_t i = 0; i < t.count; ++i) {
    if (i > 0) out += ", ";
    out += std::string(t.columns[i].name) + " " + t.columns[i].type;
  }
  return out + ");";
}

/// Every CREATE statement of the store, in one string for sqlite3_exec.
inline std::string create_all() {
  std::string out;
  for (const Table& t : kTables) out += create_table(t);
  return out;
}

/// SQL text from pieces: string literals, tables (their names) and columns (their names), e.g.
/// sql("SELECT MAX(", samples::kT, ") FROM ", samples::kTable).
inline void append_sql(std::string* out, const char* text) { *out += text; }
inline void append_sql(std::string* out, const std::string& text) { *out += text; }
inline void append_sql(std::string* out, const Column& c) { *out += c.name; }
inline void append_sql(std::string* out, const Table& t) { *out += t.name; }
template <typename... Parts>
std::string sql(const Parts&... parts) {
  std::string out;
  (append_sql(&out, parts), ...);
  return out;
}

}  // namespace auger::logger::schema
