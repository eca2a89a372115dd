#pragma once
/// Owning table for the workstation side: CSV and .augtab reading and writing.
/// Errors are thrown as TableError with the file, the line and what is wrong; the embedded query
/// path uses TableView instead and never comes here.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "auger/estimator/table_view.hpp"
#include "auger/number_text.hpp"  // format_number, which the table files are written with

namespace auger {

/// The conveyor length a table's power is for ("# L_m: 4"), when given: within these (m).
constexpr double kMinTableLength_m = 0.01;
constexpr double kMaxTableLength_m = 1000.0;

class TableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TableAxis {
  std::string name;            ///< column name with its unit, e.g. "D_mm"
  std::string unit;            ///< the unit alone, e.g. "mm" ("" for dimensionless)
  std::vector<double> values;  ///< strictly increasing
};

struct TableChannel {
  std::string name;  ///< column name, e.g. "Q_tph"
  std::string unit;  ///< e.g. "tph"
};

/// A full grid: values[flat_point * channels.size() + channel], row-major over the axes.
struct Table {
  std::vector<TableAxis> axes;
  std::vector<TableChannel> channels;
  std::vector<double> values;
  std::vector<std::pair<std::string, std::string>> metadata;  ///< in file order

  std::size_t point_count() const;
  /// Flat point index of one grid index per axis.
  std::size_t flat_index(const std::vector<std::size_t>& index) const;
  double& at(std::size_t flat_point, std::size_t channel) {
    return values[flat_point * channels.size() + channel];
  }
  double at(std::size_t flat_point, std::size_t channel) const {
    return values[flat_point * channels.size() + channel];
  }
  int find_axis(std::string_view name) const;
  int find_channel(std::string_view name) const;
  /// First metadata value of `key`, or `fallback`.
  std::string meta(std::string_view key, std::string_view fallback = {}) const;
  /// Replaces the first value of `key` or appends it.
  void set_meta(std::string_view key, std::string_view value);
};

/// Unit part of a column name: "D_mm" -> "mm", "Q_std_tph" -> "tph", "fill" -> "".
std::string unit_of_column(std::string_view name);

/// The rows of a CSV table as read, before they are placed on a grid: what a partial table
/// (a sweep's journal, a shard) is.
struct TableRows {
  std::string source;
  std::vector<std::pair<std::string, std::string>> metadata;
  std::vector<std::string> axis_names, channel_names;
  std::size_t header_line = 0;
  struct Row {
    std::size_t line;             ///< in the file
    std::vector<double> axes;     ///< in axis_names order
    std::vector<double> channels; ///< in channel_names order
  };
  std::vector<Row> rows;
};

/// Parses CSV rows with every check of parse_table_csv except the full grid.
TableRows parse_table_rows(std::string_view text, const std::string& source);

/// Parses the CSV interchange format (DESIGN.md). Axis columns are those named by a
/// "# axes: a,b,..." metadata line, or else every column before Q_tph. Requires D_mm, d_mm,
/// s_mm, n_rpm, Q_tph and P_kW. `source` names the file in error messages.
Table parse_table_csv(std::string_view text, const std::string& source);
/// Writes the CSV interchange format; numbers as the shortest text that reads back exactly.
std::string format_table_csv(const Table& table);

/// Encodes the .augtab binary (see table_view.hpp).
std::vector<std::uint8_t> encode_augtab(const Table& table);
/// Copies a validated view into an owning table.
Table table_from_view(const TableView& view);
/// Reads .augtab bytes as load_table does (TableView::open, table_from_view, validate_table,
/// check_table_values). Throws TableError naming `source` and the fault.
Table parse_augtab(const std::uint8_t* data, std::size_t size, const std::string& source);

/// Reads a CSV or .augtab file (told apart by its first bytes), validating it fully.
Table load_table(const std::string& path);
/// Writes CSV when the path ends in .csv, .augtab otherwise. Writes to a temporary file first,
/// so an existing file is replaced only by a complete one.
void save_table(const Table& table, const std::string& path);
/// Reads a whole file into bytes; throws TableError naming the path.
std::vector<std::uint8_t> read_file_bytes(const std::string& path);

/// Joins tables that each hold part of one grid (the shards of a sweep, written as partial CSV
/// with a "# partial: ..." line, or full tables in either format) into the full grid. Columns must
/// match; every grid point must come from some file; a point given twice must carry the same
/// values. Metadata is the first file's. Throws TableError naming the file, line and point.
Table merge_table_files(const std::vector<std::string>& paths);

/// Human-readable summary: axes with ranges, channels with ranges, metadata and effects.
std::string describe_table(const Table& table);
/// A C99 header holding the .augtab bytes as a const array named `symbol` (and `symbol`_len),
/// for firmware that links the table into flash.
std::string format_c_header(const std::vector<std::uint8_t>& blob, const std::string& symbol,
                            const std::string& source_name);

/// Checks a table: names, units, monotonic axes, full grid, finite values, limits.
/// Throws TableError naming `source` and the problem.
void validate_table(const Table& table, const std::string& source);
/// Checks what a table says against what can be, for the loaders (load_table,
/// parse_table_csv): Q_tph and P_kW not negative; an "L_m" within kMinTableLength_m ..
/// kMaxTableLength_m; a "bulk_density_kg_m3" within efficiency.hpp's range; every "effect" line a catalogue effect whose parameters can be
/// (effect_problem). Throws TableError naming `source` and the problem (for an effect, the line
/// and why). The writers do not call it, so that tests can still make tables that controllers
/// must refuse.
void check_table_values(const Table& table, const std::string& source);

/// The one reading of an "L_m" metadata value: true when the whole text is a number within
/// kMinTableLength_m .. kMaxTableLength_m (m). check_table_values refuses any other on load.
bool parse_table_length_m(const char* text, std::size_t length, double* length_m);
/// The conveyor length the table's power is for (its "L_m" metadata, m, read by
/// parse_table_length_m): false when the table has none or it is not such a length.
bool table_length_m(const TableView& table, double* length_m);

}  // namespace auger
