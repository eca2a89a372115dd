// PNG plots through gnuplot: the files are PNGs of the size asked for.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "skip.hpp"
#include "auger/estimator/pareto.hpp"
#include "auger/estimator/plot.hpp"
#include "auger/estimator/theory_table.hpp"
#include "auger/units.hpp"

using namespace auger;

namespace {

// Width and height from the PNG's IHDR chunk (big-endian at bytes 16..23); 0 when not a PNG.
std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& path) {
  const std::vector<std::uint8_t> b = read_file_bytes(path);
  static const std::uint8_t sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 24 || !std::equal(sig, sig + 8, b.begin()) || std::string(b.begin() + 12, b.begin() + 16) != "IHDR")
    return {0, 0};
  auto be = [&](std::size_t at) {
    return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) | (std::uint32_t{b[at + 2]} << 8) |
           std::uint32_t{b[at + 3]};
  };
  return {be(16), be(20)};
}

Table paper_table() {
  TheoryParams p;
  p.method = TheoryMethod::kBasic;
  return make_theory_table(p, {150, 200}, {60}, {100, 200}, {20, 40, 60, 80});
}

}  // namespace

TEST_CASE("speed curves of a table: one per construction") {
  const std::vector<SpeedCurve> c = speed_curves_from_table(paper_table());
  REQUIRE(c.size() == 4);
  CHECK(c[0].label == "D150 d60 s100");
  CHECK(c[3].label == "D200 d60 s200");
  CHECK(c[1].n_rpm == std::vector<double>{20, 40, 60, 80});
  // Q of the basic method grows linearly with n: Q(80) = 4 Q(20).
  CHECK(c[2].Q_tph[3] == doctest::Approx(4.0 * c[2].Q_tph[0]));
}

TEST_CASE("PNG of Q and P versus speed, and of the Pareto front" * doctest::test_suite("may_skip")) {
  if (!gnuplot_available()) return auger::test::skip("gnuplot is not installed: plot files not checked");
  const std::string dir = AUGER_BINARY_DIR;
  const std::string curves = dir + "/test_plot_curves.png";
  plot_speed_curves(speed_curves_from_table(paper_table()), curves, "basic: it's quoted", 800, 400);
  CHECK(png_size(curves) == std::make_pair(std::uint32_t{800}, std::uint32_t{400}));
  std::remove(curves.c_str());

  const ParetoResult r = pareto_from_table(paper_table(), ParetoOptions());
  const std::string front = dir + "/test_plot_pareto.png";
  plot_pareto(r, front, "front", 640, 480);
  CHECK(png_size(front) == std::make_pair(std::uint32_t{640}, std::uint32_t{480}));
  std::remove(front.c_str());
}

TEST_CASE("bad plot input is refused") {
  CHECK_THROWS_AS(plot_speed_curves({}, "x.png", "t"), std::invalid_argument);
  SpeedCurve bad{"bad", {1, 2}, {1}, {1, 2}};
  CHECK_THROWS_AS(plot_speed_curves({bad}, "x.png", "t"), std::invalid_argument);
  if (gnuplot_available()) {
    // A folder that does not exist: gnuplot cannot write, and we say so.
    SpeedCurve ok{"ok", {1, 2}, {1, 2}, {1, 2}};
    CHECK_THROWS_AS(plot_speed_curves({ok}, std::string(AUGER_BINARY_DIR) + "/no/such/dir/x.png", "t"),
                    std::runtime_error);
  }
}
