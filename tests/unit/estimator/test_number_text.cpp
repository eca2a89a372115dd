// The one set of number formatters (auger/number_text.hpp) against the forms they replaced:
// printf's conversions, an ostream of a given precision, and text that reads back exactly.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

#include "auger/number_text.hpp"

using namespace auger;

namespace {

std::string ostream_text(double v, int precision) {
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

}  // namespace

TEST_CASE("format_number is the shortest text that reads back exactly") {
  CHECK(format_number(0.359) == "0.359");
  CHECK(format_number(160) == "160");
  CHECK(format_number(1e-5) == "1e-05");
  for (double v : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, -2.5e-300, 4.9e-324}) {
    const std::string t = format_number(v);
    CHECK(std::strtod(t.c_str(), nullptr) == v);
  }
}

TEST_CASE("fixed decimals and significant digits") {
  CHECK(format_fixed(3.14159, 2) == "3.14");
  CHECK(format_fixed(2.5, 0) == "2");  // printf rounds half to even
  CHECK(format_fixed(-0.0004, 3) == "-0.000");
  CHECK(format_significant(3.14159, 3) == "3.14");
  CHECK(format_significant(1234567.0, 3) == "1.23e+06");
  CHECK(format_significant(11.3, 15) == "11.3");
  CHECK(format_significant(11.3, 17) == "11.300000000000001");
}

TEST_CASE("significant digits as an ostream of that precision writes them") {
  const double inf = std::numeric_limits<double>::infinity();
  for (int p : {4, 6, 9, 10})
    for (double v : {0.0, -1.5, 1e-7, 123456789.123, 2.0 / 3.0, 1e300, inf, -inf}) {
      CAPTURE(p);
      CAPTURE(v);
      CHECK(format_significant(v, p) == ostream_text(v, p));
    }
}

TEST_CASE("format_text writes lines longer than any fixed buffer") {
  const std::string word(700, 'x');
  const std::string t = format_text("%s %.2f %d", word.c_str(), 1.005, 42);
  CHECK(t.size() == 700 + 1 + 4 + 1 + 2);
  CHECK(t.substr(700) == " 1.00 42");  // the double nearest 1.005 lies just below it
  CHECK(format_text("%s", "").empty());
}
