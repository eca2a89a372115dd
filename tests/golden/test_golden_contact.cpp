// The DEM contact laws against their golden files (contact/<law>.csv, README.md): each table
// regenerated from its histories, and each row recomputed from its own inputs by every
// instantiation of contact::evaluate the engine can run the law with.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "contact_golden.hpp"

using namespace auger::test::golden;

namespace {

// The mismatches of one comparison, the first few in words.
struct Report {
  int count = 0;
  std::ostringstream first;
  void add(const std::string& what) {
    if (++count <= 12) first << "\n  " << what;
  }
};

// The largest magnitude of each numeric column of a table (the scale of the relative check).
std::vector<double> column_scales(const Table& t) {
  std::vector<double> s(t.columns.size(), 0.0);
  for (const auto& row : t.rows)
    for (std::size_t k = 0; k < row.size() && k < s.size(); ++k) {
      double x = 0.0;
      if (parse_number(row[k], x)) s[k] = std::max(s[k], std::abs(x));
    }
  return s;
}

// The file line of a data row: the comments, the header, then the rows.
std::size_t line_of(const Table& t, std::size_t row) { return t.comments.size() + 2 + row; }

// One cell: numbers by same_number, other cells (the case name) as text.
bool same_cell(const std::string& expected, const std::string& actual, double scale) {
  double e = 0.0, a = 0.0;
  if (parse_number(expected, e) && parse_number(actual, a)) return same_number(e, a, scale);
  return expected == actual;
}

void compare_cell(Report& r, const std::string& where, const Table& file, std::size_t row, std::size_t col,
                  const std::string& actual, const std::vector<double>& scales) {
  const std::string& expected = file.rows[row][col];
  if (same_cell(expected, actual, scales[col])) return;
  const auto& cells = file.rows[row];
  r.add(where + ", row " + std::to_string(row) + " (line " + std::to_string(line_of(file, row)) + ", case " + cells[0] +
        " step " + cells[1] + "), column " + file.columns[col] + ": expected " + expected + ", actual " + actual);
}

// The provenance lines but "made by" (which names the commit): the numbers in "name = value"
// lines compared as numbers, the rest as text.
void compare_provenance(Report& r, const std::string& law, const Table& file, const Table& now) {
  std::vector<std::string> a, b;
  for (const auto& c : file.comments)
    if (c.rfind("made by:", 0) != 0) a.push_back(c);
  for (const auto& c : now.comments)
    if (c.rfind("made by:", 0) != 0) b.push_back(c);
  if (a.size() != b.size()) {
    r.add("law " + law + ": " + std::to_string(a.size()) + " provenance lines in the file, " +
          std::to_string(b.size()) + " now");
    return;
  }
  for (std::size_t k = 0; k < a.size(); ++k) {
    const auto ea = a[k].find(" = "), eb = b[k].find(" = ");
    bool same = a[k] == b[k];
    if (!same && ea != std::string::npos && ea == eb && a[k].compare(0, ea, b[k], 0, eb) == 0)
      same = same_cell(a[k].substr(ea + 3), b[k].substr(eb + 3), 0.0);
    if (!same) r.add("law " + law + ", provenance: expected '" + a[k] + "', now '" + b[k] + "'");
  }
}

}  // namespace

TEST_CASE("golden contact: every registry law but cohesion 'none' has its golden file") {
  std::vector<LawGolden> goldens;
  REQUIRE_NOTHROW(goldens = contact_goldens());
  CHECK(goldens.size() == auger::dem::contact::laws().size() - 1);
  for (const LawGolden& g : goldens) {
    CAPTURE(g.law);
    CHECK_NOTHROW(read_table(golden_dir() + "/contact/" + g.law + ".csv"));
  }
}

TEST_CASE("golden contact: the tables regenerated and every row recomputed, through the engine's entry point") {
  MESSAGE("numbers compared " << std::string(comparison_rule()) << "; golden files in " << golden_dir());
  for (const LawGolden& g : contact_goldens()) {
    CAPTURE(g.law);
    const Table file = read_table(golden_dir() + "/contact/" + g.law + ".csv");
    const std::vector<Variant> variants = engine_variants(golden_coefficients(g));
    const Table now = contact_table(g, variants.front(), "-");
    Report r;
    compare_provenance(r, g.law, file, now);
    if (file.columns != now.columns) r.add("law " + g.law + ": the columns differ from what contact_golden.cpp writes");
    if (file.rows.size() != now.rows.size())
      r.add("law " + g.law + ": " + std::to_string(file.rows.size()) + " rows in the file, " +
            std::to_string(now.rows.size()) + " now");
    const std::vector<double> scales = column_scales(file);
    if (r.count == 0) {
      // The whole table as the generator writes it: the scripted inputs, the histories carried
      // from step to step, the outputs.
      for (std::size_t row = 0; row < file.rows.size(); ++row)
        for (std::size_t col = 0; col < file.columns.size(); ++col)
          compare_cell(r, "law " + g.law + ", regenerated with " + variant_name(variants.front()), file, row, col,
                       now.rows[row][col], scales);
      // Each row from its own inputs, by each instantiation.
      const auto first_out = static_cast<std::size_t>(contact_input_columns(file));
      REQUIRE(first_out < file.columns.size());
      for (const Variant& v : variants)
        for (std::size_t row = 0; row < file.rows.size(); ++row) {
          const std::vector<std::string> out = recompute_row(g, v, file, row);
          REQUIRE(out.size() == file.columns.size() - first_out);
          for (std::size_t k = 0; k < out.size(); ++k)
            compare_cell(r, "law " + g.law + ", row recomputed with " + variant_name(v), file, row, first_out + k,
                         out[k], scales);
        }
    }
    MESSAGE("law " << g.law << ": " << file.rows.size() << " rows x " << file.columns.size() << " columns, "
                   << variants.size() << " instantiations; " << r.count << " mismatches" << r.first.str());
    CHECK(r.count == 0);
  }
}
