// Measured records: the CSV of DESIGN.md and the logger's SQLite database.
#include <doctest/doctest.h>
#include <sqlite3.h>

#include <cstdio>
#include <string>

#include "auger/diagnosis/measured.hpp"

using namespace auger::diagnosis;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_measured_csv(text, "rec.csv");
  } catch (const MeasuredError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("measured CSV: columns in any order, optional ones, round trip") {
  const MeasuredRecord r = parse_measured_csv(
      "# plant: test\nQ_tph,t_s,n_rpm,P_kW,hours\n5.0,0,60,0.3,100\n5.5,1,61,0.31,100.1\n", "a.csv");
  REQUIRE(r.size() == 2);
  CHECK(r.t_s[1] == 1.0);
  CHECK(r.n_rpm[0] == 60.0);
  CHECK(r.Q_tph[1] == 5.5);
  CHECK(r.has_hours);
  CHECK_FALSE(r.has_hopper_level);
  CHECK_FALSE(r.has_geometry);
  const MeasuredRecord back = parse_measured_csv(format_measured_csv(r), "b.csv");
  CHECK(back.size() == 2);
  CHECK(back.P_kW[1] == doctest::Approx(0.31));
  CHECK(back.hours[1] == doctest::Approx(100.1));
}

TEST_CASE("measured CSV: errors name file, line and field") {
  CHECK(error_of("t_s,n_rpm,P_kW\n0,1,2\n").find("rec.csv:1: missing column 'Q_tph'") != std::string::npos);
  CHECK(error_of("t_s,n_rpm,P_kW,Q_tph\n0,1,2,3\n1,x,2,3\n").find("rec.csv:3: field 'n_rpm' = 'x'") != std::string::npos);
  CHECK(error_of("t_s,n_rpm,P_kW,Q_tph\n5,1,2,3\n1,1,2,3\n").find("rec.csv:3: field 't_s'") != std::string::npos);
  CHECK(error_of("t_s,n_rpm,P_kW,Q_tph,speed\n").find("unknown column 'speed'") != std::string::npos);
  CHECK(error_of("t_s,n_rpm,P_kW,Q_tph\n0,1,2\n").find("rec.csv:2: has 3 fields") != std::string::npos);
  CHECK(error_of("t_s,n_rpm,P_kW,Q_tph,hopper_level\n0,1,2,3,1.7\n").find("hopper_level") != std::string::npos);
  CHECK(error_of("t_s,n_rpm,P_kW,Q_tph,D_mm,d_mm,s_mm\n0,1,2,3,160,60,160\n1,1,2,3,200,60,160\n")
            .find("geometry changes") != std::string::npos);
}

TEST_CASE("the logger's SQLite database reads like the CSV") {
  const std::string path = std::string(AUGER_BINARY_DIR) + "/test_diag_measured.sqlite";
  std::remove(path.c_str());
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  const char* schema =
      "CREATE TABLE samples (t_s REAL NOT NULL, n_rpm REAL, P_kW REAL, Q_tph REAL, hopper_level REAL,"
      " hours REAL, Q_pred_tph REAL, P_pred_kW REAL, Q_resid_tph REAL, P_resid_kW REAL, n_suggested_rpm REAL);"
      "CREATE TABLE plant (key TEXT PRIMARY KEY, value TEXT);"
      "INSERT INTO plant VALUES ('D_mm','160'),('d_mm','60'),('s_mm','160'),('L_m','4'),('table','t.augtab');"
      "INSERT INTO samples (t_s,n_rpm,P_kW,Q_tph,hopper_level,hours) VALUES"
      " (1.0, 60, 0.3, 5.0, 0.5, 10.0), (0.0, 50, 0.25, 4.2, 0.6, 9.9), (2.0, NULL, 0.3, 5.0, 0.5, 10.0);";
  REQUIRE(sqlite3_exec(db, schema, nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(db);
  const MeasuredRecord r = load_measured(path);
  REQUIRE(r.size() == 2);  // the row without a speed is skipped
  CHECK(r.t_s[0] == 0.0);  // ordered by time
  CHECK(r.n_rpm[0] == 50.0);
  CHECK(r.hopper_level[1] == 0.5);
  CHECK(r.has_geometry);
  CHECK(r.D_mm == 160.0);
  CHECK(r.s_mm == 160.0);
  CHECK(r.model_hint == "t.augtab");
  std::remove(path.c_str());
}

TEST_CASE("measured CSV: a UTF-8 byte order mark is accepted, repeated rows are kept once and counted") {
  const std::string rows = "t_s,n_rpm,P_kW,Q_tph\n0,50,0.25,4.2\n1,60,0.3,5.0\n";
  const MeasuredRecord bom = parse_measured_csv("\xEF\xBB\xBF" + rows, "bom.csv");
  CHECK(bom.size() == 2);
  const MeasuredRecord twice =
      parse_measured_csv("t_s,n_rpm,P_kW,Q_tph\n0,50,0.25,4.2\n0,50,0.25,4.2\n1,60,0.3,5.0\n1,60,0.3,5.0\n", "twice.csv");
  CHECK(twice.size() == 2);
  CHECK(twice.duplicates_dropped == 2);
  CHECK(parse_measured_csv(rows, "once.csv").duplicates_dropped == 0);
}

TEST_CASE("the logger's SQLite database: TEXT, NULL or non-finite numbers are refused with table, row and column") {
  const std::string path = std::string(AUGER_BINARY_DIR) + "/test_diag_measured_types.sqlite";
  auto make = [&path](const std::string& rows) {
    std::remove(path.c_str());
    sqlite3* db = nullptr;
    REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
    const std::string sql =
        "CREATE TABLE samples (t_s REAL, n_rpm REAL, P_kW REAL, Q_tph REAL, hopper_level REAL, hours REAL);"
        "INSERT INTO samples VALUES " + rows + ";";
    REQUIRE(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(db);
  };
  auto error = [&path]() {
    try {
      (void)load_measured(path);
    } catch (const MeasuredError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  make("(0, 50, 0.25, 4.2, 0.5, 10), (1, 'fast', 0.3, 5.0, 0.5, 10)");
  CHECK(error().find("table samples, row 2, column 'n_rpm': 'fast' is not a number") != std::string::npos);
  make("(NULL, 50, 0.25, 4.2, 0.5, 10)");
  CHECK(error().find("column 't_s': NULL is not a number") != std::string::npos);
  make("('nan', 50, 0.25, 4.2, 0.5, 10)");
  CHECK(error().find("column 't_s': 'nan'") != std::string::npos);
  make("(0, 50, 9e999, 4.2, 0.5, 10)");
  CHECK(error().find("column 'P_kW' is not finite") != std::string::npos);
  make("(0, 50, 0.25, 4.2, NULL, NULL), (0, 50, 0.25, 4.2, NULL, NULL), (1, 60, 0.3, 5.0, NULL, NULL)");
  CHECK(error() == "");
  const MeasuredRecord r = load_measured(path);
  CHECK(r.size() == 2);
  CHECK(r.duplicates_dropped == 1);
  // A level column with no number in any row: a plant without a level sensor, no level.
  CHECK_FALSE(r.has_hopper_level);
  CHECK(r.has_hours);
  make("(0, 50, 0.25, 4.2, NULL, 1), (1, 60, 0.3, 5.0, 0.4, 2)");
  const MeasuredRecord some = load_measured(path);
  CHECK(some.has_hopper_level);
  CHECK(some.hopper_level[0] == 0.0);  // a NULL among numbers: a missing reading, 0
  CHECK(some.hopper_level[1] == 0.4);
  std::remove(path.c_str());
}
