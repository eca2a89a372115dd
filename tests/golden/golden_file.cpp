// Golden tables (golden_file.hpp): the text format, %.17g numbers and how recomputed numbers are
// compared with stored ones.
#include "golden_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace auger::test::golden {

namespace {

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string join_cells(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (k) line += ',';
    line += cells[k];
  }
  return line;
}

}  // namespace

std::string format_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool parse_number(const std::string& cell, double& v) {
  if (cell.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() && errno != ERANGE;
}

void write_table(const std::string& path, const Table& t) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot be written");
  for (const std::string& c : t.comments) out << (c.empty() ? "#" : "# " + c) << '\n';
  out << join_cells(t.columns) << '\n';
  for (const auto& r : t.rows) out << join_cells(r) << '\n';
  if (!out.flush()) throw std::runtime_error(path + ": write failed");
}

Table read_table(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be opened (a golden file missing?)");
  Table t;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      t.comments.push_back(line.size() > 2 ? line.substr(2) : "");
      continue;
    }
    std::vector<std::string> cells = split_cells(line);
    if (t.columns.empty()) {
      t.columns = std::move(cells);
      continue;
    }
    if (cells.size() != t.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                               " cells, the header has " + std::to_string(t.columns.size()));
    t.rows.push_back(std::move(cells));
  }
  if (t.columns.empty()) throw std::runtime_error(path + ": no header row");
  return t;
}

int column_index(const Table& t, const std::string& name) {
  const auto at = std::find(t.columns.begin(), t.columns.end(), name);
  return at == t.columns.end() ? -1 : static_cast<int>(at - t.columns.begin());
}

bool compare_bit_for_bit() {
#if defined(__x86_64__) && !defined(__FMA__)
  return true;
#else
  return false;
#endif
}

bool same_number(double expected, double actual, double scale) {
  if (compare_bit_for_bit()) return expected == actual;
  const double m = std::max({std::abs(expected), std::abs(actual), std::abs(scale)});
  return std::abs(expected - actual) <= 1e-12 * m;
}

const char* comparison_rule() {
  return compare_bit_for_bit() ? "bit for bit (x86-64, no FMA)"
                               : "relative 1e-12 of the column's scale (not x86-64, or FMA)";
}

std::string golden_dir() {
  if (const char* d = std::getenv("AUGER_GOLDEN_DIR"); d != nullptr && *d != '\0') return d;
  return std::string(AUGER_SOURCE_DIR) + "/tests/golden";
}

}  // namespace auger::test::golden
