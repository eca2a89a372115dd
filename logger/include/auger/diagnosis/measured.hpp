#pragma once
/// Measured records: what a plant or a lab logged, in the measured-data CSV of DESIGN.md
/// (`t_s,n_rpm,P_kW,Q_tph[,hopper_level][,hours][,D_mm,d_mm,s_mm]`) or in the logger's SQLite
/// database (tables `samples` and `plant`). Columns keep the units of the file (named in each
/// member); the fits work in the catalogue's units (rpm, t/h, kW, s, h).
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace auger::diagnosis {

/// Bad measured data or I/O: the message names the file, the line and the field.
class MeasuredError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One record in time order, one screw.
struct MeasuredRecord {
  std::vector<double> t_s;           ///< time of each sample, s, non-decreasing
  std::vector<double> n_rpm;         ///< screw speed
  std::vector<double> P_kW;          ///< drive power as measured
  std::vector<double> Q_tph;         ///< weighed flow
  std::vector<double> hopper_level;  ///< 0..1; zeros when the file has no column
  std::vector<double> hours;         ///< operating hours; zeros when the file has no column
  bool has_hopper_level = false;
  bool has_hours = false;
  bool has_geometry = false;         ///< geometry columns (or the plant table) were present
  double D_mm = 0.0, d_mm = 0.0, s_mm = 0.0;
  std::string model_hint;            ///< the logger's `plant.table` entry, when read from SQLite
  std::string source;                ///< file name for messages
  /// Rows that repeated the row before them exactly (same time and values), left out; the
  /// caller warns about them.
  std::size_t duplicates_dropped = 0;

  std::size_t size() const { return t_s.size(); }
  /// Appends one sample (hopper level and hours may be zero when absent).
  void push(double t, double n, double P, double Q, double level, double h);
};

/// Parses the measured-data CSV (a leading UTF-8 byte order mark is skipped; a row equal to the
/// one before it is dropped and counted). Throws MeasuredError naming `source`, line and column.
MeasuredRecord parse_measured_csv(std::string_view text, const std::string& source);
/// Reads the logger's database (sqlite3 prepared statements, read-only). Rows with a NULL
/// n_rpm, P_kW or Q_tph are skipped (the logger writes them when a signal is missing); a NULL
/// t_s, or TEXT or a BLOB in any of the columns, is refused naming the table, row and column; a
/// NULL hopper_level or hours reads as 0; a sample equal to the one before it is dropped and
/// counted.
MeasuredRecord read_measured_sqlite(const std::string& path);
/// Reads a CSV or an SQLite database, told apart by the first 16 bytes.
MeasuredRecord load_measured(const std::string& path);

/// Writes the measured-data CSV with every column (geometry columns when has_geometry).
std::string format_measured_csv(const MeasuredRecord& record);
/// Writes the CSV to a file; throws MeasuredError on I/O failure.
void save_measured_csv(const MeasuredRecord& record, const std::string& path);

}  // namespace auger::diagnosis
