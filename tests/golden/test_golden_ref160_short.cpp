// A short REF-160 run from the shared start state on 1 and on 2 threads against its golden digest
// (ref160_short.txt, README.md): sums of the particle state, the screw's load, the kinetic energy.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "auger/dem/scenario/ref160.hpp"
#include "ref160_golden.hpp"
#include "skip.hpp"

using namespace auger::test::golden;

TEST_CASE("golden REF-160: 200 steps on 1 and on 2 threads give the golden digest") {
  std::string case_dir;
  try {
    case_dir = auger::dem::find_ref160_dir();
  } catch (const std::runtime_error& e) {
    return auger::test::skip(std::string("no shared REF-160 case: ") + e.what());
  }
  const std::string path = golden_dir() + "/ref160_short.txt";
  const Table file = read_table(path);
  MESSAGE("numbers compared " << std::string(comparison_rule()) << "; " << path);
  for (int threads : kRef160Threads) {
    CAPTURE(threads);
    const int col = column_index(file, "threads_" + std::to_string(threads));
    REQUIRE(col > 0);
    const Digest d = ref160_digest(case_dir, threads);
    REQUIRE(d.size() == file.rows.size());
    int mismatches = 0;
    for (std::size_t q = 0; q < d.size(); ++q) {
      const auto& row = file.rows[q];
      const std::string actual = format_number(d[q].second);
      double e = 0.0;
      const bool ok = row[0] == d[q].first && parse_number(row[static_cast<std::size_t>(col)], e) &&
                      same_number(e, d[q].second, 0.0);
      if (!ok) {
        ++mismatches;
        const std::string name = row[0] == d[q].first ? row[0] : row[0] + " (now " + d[q].first + ")";
        MESSAGE("ref160_short, threads " << threads << ", row " << q << " (line " << file.comments.size() + 2 + q
                                         << "), quantity " << name << ": expected "
                                         << row[static_cast<std::size_t>(col)] << ", actual " << actual);
      }
    }
    CHECK(mismatches == 0);
  }
}
