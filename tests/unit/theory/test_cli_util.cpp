// The value lists of the command line (apps/cli_util.cpp).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "cli_util.hpp"

using auger::cli::parse_number;
using auger::cli::parse_range;

TEST_CASE("values, ranges and lists") {
  CHECK(parse_range("40") == std::vector<double>{40});
  CHECK(parse_range("20:70:10") == std::vector<double>{20, 30, 40, 50, 60, 70});
  CHECK(parse_range("20:65:10") == std::vector<double>{20, 30, 40, 50, 60});
  CHECK(parse_range("70:20:-25") == std::vector<double>{70, 45, 20});
  CHECK(parse_range("150:200") == std::vector<double>{150, 200});
  CHECK(parse_range("150, 200,250") == std::vector<double>{150, 200, 250});
  CHECK(parse_range("10,20:40:10") == std::vector<double>{10, 20, 30, 40});
  // The stop is hit exactly even when the steps do not add up in binary.
  const auto v = parse_range("0:1:0.1");
  REQUIRE(v.size() == 11);
  CHECK(v.back() == 1.0);
}

TEST_CASE("bad value lists name the text and the problem") {
  CHECK_THROWS_WITH_AS(parse_range("20:x:10"), doctest::Contains("'x' is not a number"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(parse_range("20:70:0"), doctest::Contains("step is zero"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(parse_range("20:70:-10"), doctest::Contains("walks away"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(parse_range("1:2:3:4"), doctest::Contains("start:stop:step"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(parse_range("0:1e9:1"), doctest::Contains("more than"), std::invalid_argument);
  CHECK_THROWS_AS(parse_range(""), std::invalid_argument);
  CHECK_THROWS_AS(parse_range("nan"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(parse_range("20:x", "--n"), doctest::Contains("--n: '20:x'"), std::invalid_argument);
  CHECK(parse_number(" 2.5 ", "--axis fill") == 2.5);
  CHECK_THROWS_WITH_AS(parse_number("2.5x", "--axis fill"), doctest::Contains("--axis fill: '2.5x'"),
                       std::invalid_argument);
}

TEST_CASE("an output that is an input is refused, by path or by the file it names") {
  const std::string dir = std::string(AUGER_BINARY_DIR) + "/test_cli_util_overwrite";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir + "/rec.csv") << "t_s,n_rpm,P_kW,Q_tph\n"; }
  CHECK_THROWS_WITH_AS(auger::cli::refuse_overwriting_inputs(dir + "/rec.csv", "--json", {{"--measured", dir + "/rec.csv"}}),
                       doctest::Contains("is the --measured file"), std::invalid_argument);
  CHECK_THROWS_AS(auger::cli::refuse_overwriting_inputs(dir + "/./rec.csv", "--json", {{"--measured", dir + "/rec.csv"}}),
                  std::invalid_argument);
  std::filesystem::remove(dir + "/link.csv");
  std::filesystem::create_symlink(dir + "/rec.csv", dir + "/link.csv");
  CHECK_THROWS_AS(auger::cli::refuse_overwriting_inputs(dir + "/link.csv", "--extended", {{"--table", dir + "/rec.csv"}}),
                  std::invalid_argument);
  CHECK_NOTHROW(auger::cli::refuse_overwriting_inputs(dir + "/out.json", "--json", {{"--measured", dir + "/rec.csv"}, {"--table", ""}}));
}
