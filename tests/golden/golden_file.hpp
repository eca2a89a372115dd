#pragma once
// Golden files of the regression tests (README.md): '#' provenance lines, a header row and rows
// of cells, numbers written %.17g; read back, and numbers compared bit for bit or within 1e-12.
#include <string>
#include <vector>

namespace auger::test::golden {

/// A golden table as it is stored: comment lines, then comma-separated rows under a header row.
struct Table {
  std::vector<std::string> comments;           ///< the '#' lines, without "# "
  std::vector<std::string> columns;            ///< the header row
  std::vector<std::vector<std::string>> rows;  ///< each as many cells as columns
};

/// v written "%.17g": read back with parse_number it is the same double.
std::string format_number(double v);
/// The number in a cell; false when the cell is not all of a number.
bool parse_number(const std::string& cell, double& v);

/// Writes the table to path (no other file touched). Throws std::runtime_error naming the file.
void write_table(const std::string& path, const Table& t);
/// Reads a table written by write_table. Throws std::runtime_error naming the file and line
/// (missing file, a row with the wrong number of cells).
Table read_table(const std::string& path);

/// The index of a column by name; -1 when absent.
int column_index(const Table& t, const std::string& name);

/// True where the build runs the same IEEE operations as the generator (x86-64 with no fused
/// multiply-add in the instruction set: GCC contracts a*b+c in C++ wherever FMA is available),
/// so that a recomputed number must equal the stored one bit for bit.
bool compare_bit_for_bit();
/// Whether actual matches expected: == where compare_bit_for_bit(), else within a relative
/// 1e-12 of the larger of |expected|, |actual| and scale (the column's largest magnitude, so that
/// a component that is zero in one build and 1e-30 in another still matches).
bool same_number(double expected, double actual, double scale);
/// How the numbers are compared here, in words (for the test's report).
const char* comparison_rule();

/// The golden files' folder: $AUGER_GOLDEN_DIR when set (a scratch copy, for example), else the
/// source tree's tests/golden.
std::string golden_dir();

}  // namespace auger::test::golden
