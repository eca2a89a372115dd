// Block and batch means of a time-series CSV (series_file.hpp), the rule both codes' series share.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "auger/dem/measure/series_file.hpp"
#include "validation/dem_test_util.hpp"

using namespace auger::dem;
using auger::dem::testing::write_scratch;

TEST_CASE("series: rows before the window are left out, blocks averaged, batch means over the blocks") {
  // Rows every 0.01 s; a warm-up value 100 before t = 1; then blocks of 0.1 s whose means are
  // 1, 2, ..., 8 (each block's rows: its mean - 0.5 and + 0.5, alternately), a label column.
  std::string text = "# comment\nt_s,phase,Q_kg_s,torque_N_m\n";
  for (int k = 1; k <= 100; ++k) text += std::to_string(0.01 * k) + ",warmup,100,100\n";
  for (int b = 0; b < 8; ++b)
    for (int r = 1; r <= 10; ++r) {
      const double t = 1.0 + 0.1 * b + 0.01 * r, v = (b + 1) + (r % 2 ? -0.5 : 0.5);
      text += std::to_string(t) + ",measure," + std::to_string(v) + "," + std::to_string(-v) + "\n";
    }
  const std::string path = write_scratch("series_blocks.csv", text);
  const SeriesFileStats st = analyse_series_csv(path, 1.0 + 1e-9, 0.1, 4);
  CHECK(st.rows == 80);
  CHECK(st.blocks == 8);
  REQUIRE(st.columns.size() == 2);  // the label column is not analysed
  const SeriesColumnStats& q = st.column("Q_kg_s");
  CHECK(q.stats.mean == doctest::Approx(4.5));
  // Batches of two blocks: means 1.5, 3.5, 5.5, 7.5; their sd 2.582 over sqrt(4).
  CHECK(q.stats.stderr_ == doctest::Approx(std::sqrt(20.0 / 3.0) / 2.0));
  CHECK(st.column("torque_N_m").stats.mean == doctest::Approx(-4.5));
  // A steady rise: halves 1.5, 3.5 and 5.5, 7.5 (batch means of two blocks, standard error 1
  // each): the second half is 4 above the first, sqrt(2) standard errors apart per unit.
  CHECK(q.drift_z == doctest::Approx(4.0 / std::sqrt(2.0)));
  CHECK_THROWS_AS(st.column("power_W"), std::out_of_range);
  std::remove(path.c_str());
}

TEST_CASE("series: a flat noisy series shows no drift; too short a window and bad rows are refused") {
  std::string text = "t_s,Q_kg_s\n";
  for (int k = 1; k <= 1600; ++k) text += std::to_string(0.001 * k) + "," + std::to_string(2.0 + ((k * 7919) % 13 - 6) * 0.01) + "\n";
  const std::string path = write_scratch("series_flat.csv", text);
  const SeriesFileStats st = analyse_series_csv(path, 0.0, 0.1, 8);
  CHECK(st.blocks == 16);
  CHECK(st.column("Q_kg_s").stats.mean == doctest::Approx(2.0).epsilon(1e-3));
  CHECK(std::abs(st.column("Q_kg_s").drift_z) < 3.0);
  CHECK_THROWS_WITH_AS(analyse_series_csv(path, 1.0, 0.1, 8), doctest::Contains("fewer than 2 x 8"), std::runtime_error);
  const std::string bad = write_scratch("series_bad.csv", "t_s,Q_kg_s\n0.1,1\n0.2,nan\n");
  CHECK_THROWS_WITH_AS(analyse_series_csv(bad, 0.0, 0.1, 1), doctest::Contains("series_bad.csv:3"), std::runtime_error);
  const std::string no_t = write_scratch("series_no_t.csv", "time,Q\n0.1,1\n");
  CHECK_THROWS_WITH_AS(analyse_series_csv(no_t, 0.0, 0.1, 1), doctest::Contains("no t_s"), std::runtime_error);
  std::remove(path.c_str());
  std::remove(bad.c_str());
  std::remove(no_t.c_str());
}
