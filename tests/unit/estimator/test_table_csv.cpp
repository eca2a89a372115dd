// The CSV interchange format: parsing, exact round trips, and error messages that say where.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "auger/estimator/limits.hpp"

#include "table_fixtures.hpp"

using namespace auger;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_table_csv(text, "t.csv");
  } catch (const TableError& e) {
    return e.what();
  }
  return "";
}

const char* kGood =
    "# L_m: 4.0\n"
    "# material: cement\n"
    "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n"
    "160,70,75,20,1.71,0.102\n"
    "160,70,75,50,4.28,0.256\n"
    "160,70,75,70,5.99,0.359\n";

}  // namespace

TEST_CASE("a one-screw table over speed parses into four axes, two channels and metadata") {
  const Table t = parse_table_csv(kGood, "t.csv");
  REQUIRE(t.axes.size() == 4);
  CHECK(t.axes[0].values == std::vector<double>{160});
  CHECK(t.axes[3].values == std::vector<double>{20, 50, 70});
  CHECK(t.axes[3].unit == "rpm");
  REQUIRE(t.channels.size() == 2);
  CHECK(t.channels[0].unit == "tph");
  CHECK(t.at(1, 0) == 4.28);
  CHECK(t.meta("L_m") == "4.0");
  CHECK(t.meta("material") == "cement");
}

TEST_CASE("rows in any order land on their grid point") {
  const Table t = parse_table_csv(
      "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n"
      "200,60,100,80,4,0.4\n150,60,100,80,2,0.2\n200,60,100,20,3,0.3\n150,60,100,20,1,0.1\n",
      "t.csv");
  CHECK(t.at(t.flat_index({0, 0, 0, 0}), 0) == 1);
  CHECK(t.at(t.flat_index({0, 0, 0, 1}), 0) == 2);
  CHECK(t.at(t.flat_index({1, 0, 0, 0}), 0) == 3);
  CHECK(t.at(t.flat_index({1, 0, 0, 1}), 0) == 4);
}

TEST_CASE("CSV -> .augtab -> CSV keeps every value and the metadata exactly") {
  Table t = test::make_table({150, 200}, {60}, {100, 150, 200}, {20, 50, 80},
                             [](double D, double, double s, double n, double* Q, double* P) {
                               *Q = D * s * n / 7.0e5 + 1.0 / 3.0;
                               *P = 0.1 + n * 1e-3 / 3.0;
                             });
  t.set_meta("source", "theory basic psi=0.9 c0=5.5");
  const std::string csv = format_table_csv(t);
  const Table from_csv = parse_table_csv(csv, "a.csv");
  CHECK(from_csv.values == t.values);
  const auto blob = encode_augtab(from_csv);
  TableView v;
  REQUIRE(v.open(blob.data(), blob.size()) == Status::kOk);
  const Table back = table_from_view(v);
  CHECK(format_table_csv(back) == csv);
}

TEST_CASE("table_length_m reads the L_m the power is for, and nothing that is not a length") {
  Table t = test::make_table({150}, {60}, {100}, {20, 50}, [](double, double, double, double n, double* Q, double* P) {
    *Q = n / 10.0;
    *P = n / 100.0;
  });
  auto length = [&t](const char* text, double* L) {
    t.metadata.clear();
    if (text != nullptr) t.set_meta("L_m", text);
    const auto blob = encode_augtab(t);
    TableView v;
    REQUIRE(v.open(blob.data(), blob.size()) == Status::kOk);
    return table_length_m(v, L);
  };
  double L = -1.0;
  CHECK(length("4.5", &L));
  CHECK(L == 4.5);
  // One rule with check_table_values: a length within the range, the whole text a number.
  for (const char* bad : {"abc", "0", "-4", "inf", "nan", "", "1e-300", "4.5m", "1e9"}) {
    CAPTURE(bad);
    L = -1.0;
    CHECK_FALSE(length(bad, &L));
    CHECK(L == -1.0);
  }
  CHECK_FALSE(length(nullptr, &L));
}

TEST_CASE("an extra axis such as fill: before Q_tph, or named by '# axes:'") {
  const Table a = parse_table_csv(
      "D_mm,d_mm,s_mm,n_rpm,fill,Q_tph,P_kW\n"
      "160,70,75,20,0.5,1,0.1\n160,70,75,20,1.0,2,0.2\n", "t.csv");
  CHECK(a.axes.size() == 5);
  CHECK(a.axes[4].name == "fill");
  CHECK(a.axes[4].unit == "");
  const Table b = parse_table_csv(
      "# axes: D_mm,d_mm,s_mm,n_rpm,fill\n"
      "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW,fill\n"
      "160,70,75,20,1,0.1,0.5\n160,70,75,20,2,0.2,1.0\n", "t.csv");
  CHECK(b.axes.size() == 5);
  CHECK(b.channels.size() == 2);
  // A table whose axes are not the columns before Q_tph writes '# axes:' so it reads back.
  CHECK(parse_table_csv(format_table_csv(b), "b.csv").axes.size() == 5);
}

TEST_CASE("fill after Q_tph is a channel, as in a sweep's output") {
  const Table t = parse_table_csv(
      "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW,fill,Q_std_tph\n160,70,75,20,1,0.1,0.9,0.01\n", "t.csv");
  CHECK(t.axes.size() == 4);
  REQUIRE(t.channels.size() == 4);
  CHECK(t.channels[3].unit == "tph");
}

TEST_CASE("bad CSV gets an error naming the file, the line and the problem") {
  SUBCASE("missing column, with the header's line") {
    const std::string e = error_of("# c: x\nD_mm,d_mm,s_mm,n_rpm,Q_tph\n160,70,75,20,1\n");
    CHECK(e.find("t.csv:2") != std::string::npos);
    CHECK(e.find("missing column P_kW") != std::string::npos);
  }
  SUBCASE("not a full grid names the missing point") {
    const std::string e = error_of(
        "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n150,60,100,20,1,1\n150,60,100,50,1,1\n200,60,100,20,1,1\n");
    CHECK(e.find("not a full grid") != std::string::npos);
    CHECK(e.find("D_mm=200, d_mm=60, s_mm=100, n_rpm=50") != std::string::npos);
  }
  SUBCASE("duplicate rows name both lines") {
    const std::string e = error_of("D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n150,60,100,20,1,1\n150,60,100,20,2,2\n");
    CHECK(e.find("t.csv:3") != std::string::npos);
    CHECK(e.find("duplicate") != std::string::npos);
    CHECK(e.find("line 2") != std::string::npos);
  }
  SUBCASE("NaN names the line and the column") {
    const std::string e = error_of("D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n150,60,100,20,1,1\n150,60,100,50,nan,1\n");
    CHECK(e.find("t.csv:3") != std::string::npos);
    CHECK(e.find("Q_tph") != std::string::npos);
    CHECK(e.find("NaN") != std::string::npos);
  }
  SUBCASE("text where a number belongs") {
    const std::string e = error_of("D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n150,60,100,twenty,1,1\n");
    CHECK(e.find("t.csv:2") != std::string::npos);
    CHECK(e.find("n_rpm") != std::string::npos);
  }
  SUBCASE("a short row") {
    const std::string e = error_of("D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n150,60,100,20,1\n");
    CHECK(e.find("t.csv:2") != std::string::npos);
    CHECK(e.find("5 fields") != std::string::npos);
  }
  SUBCASE("no data") { CHECK(error_of("D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n").find("no data rows") != std::string::npos); }
}

TEST_CASE("load_table tells a binary table from CSV and names a foreign file") {
  const std::string dir = AUGER_BINARY_DIR;
  const std::string csv_path = dir + "/load_test.csv";
  const std::string bin_path = dir + "/load_test.augtab";
  const Table t = parse_table_csv(kGood, "t.csv");
  save_table(t, csv_path);
  save_table(t, bin_path);
  CHECK(load_table(csv_path).values == t.values);
  CHECK(load_table(bin_path).values == t.values);
  // A CSV written under the binary name: the loader says the magic is wrong.
  save_table(t, csv_path);
  std::rename(csv_path.c_str(), bin_path.c_str());
  try {
    load_table(bin_path);
    FAIL("expected an error");
  } catch (const TableError& e) {
    CHECK(std::string(e.what()).find("wrong magic") != std::string::npos);
  }
  std::remove(bin_path.c_str());
  CHECK_THROWS_AS(load_table(dir + "/does_not_exist.csv"), TableError);
}

TEST_CASE("unit_of_column reads the unit suffix") {
  CHECK(unit_of_column("D_mm") == "mm");
  CHECK(unit_of_column("Q_std_tph") == "tph");
  CHECK(unit_of_column("speed_rad_s") == "rad_s");
  CHECK(unit_of_column("fill") == "");
  CHECK(unit_of_column("specific_energy_kWh_per_t") == "kWh_per_t");
}

TEST_CASE("merge joins the partial tables of a sweep's shards and names gaps and conflicts") {
  const std::string dir = AUGER_BINARY_DIR;
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  };
  const std::string head = "# partial: shard\nD_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n";
  // The cases of a 2 x 2 grid dealt out in turn: neither shard is a grid of its own.
  const std::string a = write("shard0.csv", head + "160,70,75,20,1,0.1\n160,70,100,30,4,0.4\n");
  const std::string b = write("shard1.csv", head + "160,70,75,30,2,0.2\n160,70,100,20,3,0.3\n");
  CHECK_THROWS_WITH_AS(load_table(a), doctest::Contains("auger table merge"), TableError);
  const Table m = merge_table_files({a, b});
  CHECK(m.axes[2].values == std::vector<double>{75, 100});
  CHECK(m.at(m.flat_index({0, 0, 1, 0}), 0) == 3);
  CHECK(m.meta("merged_from") == "2 tables");
  CHECK(m.meta("partial").empty());
  // Overlap with equal values is fine; with other values it names both places.
  const std::string same = write("same.csv", head + "160,70,75,30,2,0.2\n");
  CHECK_NOTHROW(merge_table_files({a, b, same}));
  const std::string other = write("other.csv", head + "160,70,75,30,2.5,0.2\n");
  CHECK_THROWS_WITH_AS(merge_table_files({a, b, other}), doctest::Contains("shard1.csv:3"), TableError);
  CHECK_THROWS_WITH_AS(merge_table_files({a}), doctest::Contains("missing D_mm=160, d_mm=70, s_mm=75, n_rpm=30"),
                       TableError);
  // A full .augtab table takes part like any shard.
  save_table(m, dir + "/merged.augtab");
  CHECK(merge_table_files({dir + "/merged.augtab", a}).values == m.values);
}

TEST_CASE("validate_table refuses a table the loaders would, naming the source and the problem") {
  const Table good = test::make_table({150, 200}, {60}, {100}, {20, 50}, test::linear_model);
  CHECK_NOTHROW(validate_table(good, "good.csv"));
  struct Bad {
    const char* what;
    std::function<void(Table&)> edit;
    const char* says;
  };
  const std::vector<Bad> bad = {
      {"no axes", [](Table& t) { t.axes.clear(); t.values.clear(); }, "no axes"},
      {"too many axes",
       [](Table& t) {
         for (std::size_t k = t.axes.size(); k <= kMaxAxes; ++k) t.axes.push_back({"x" + std::to_string(k), "", {1.0}});
       },
       "axes"},
      {"no channels", [](Table& t) { t.channels.clear(); }, "no channels"},
      {"too many channels",
       [](Table& t) {
         const Table before = t;
         for (std::size_t k = t.channels.size(); k <= kMaxChannels; ++k) t.channels.push_back({"c" + std::to_string(k), ""});
         std::vector<double> v;
         for (std::size_t p = 0; p < t.point_count(); ++p)
           for (std::size_t c = 0; c < t.channels.size(); ++c)
             v.push_back(c < before.channels.size() ? before.at(p, c) : 0.0);
         t.values = v;
       },
       "channels"},
      {"a duplicate column", [](Table& t) { t.channels[1].name = "Q_tph"; }, "twice"},
      {"a missing axis", [](Table& t) { t.axes[3].name = "x_rpm"; }, "n_rpm"},
      {"a missing channel", [](Table& t) { t.channels[1].name = "X_kW"; }, "P_kW"},
      {"an axis not increasing", [](Table& t) { std::swap(t.axes[0].values[0], t.axes[0].values[1]); }, "increasing"},
      {"a NaN axis point", [](Table& t) { t.axes[3].values[1] = std::nan(""); }, "NaN"},
      {"a NaN value", [](Table& t) { t.values[3] = std::nan(""); }, "NaN"},
      {"values short of the grid", [](Table& t) { t.values.pop_back(); }, "values"},
      {"a name too long", [](Table& t) { t.channels[1].name = std::string(40, 'P'); }, "longer"},
  };
  for (const Bad& b : bad) {
    Table t = good;
    b.edit(t);
    INFO(std::string(b.what));
    CHECK_THROWS_WITH_AS(validate_table(t, "bad.csv"), doctest::Contains("bad.csv"), TableError);
    CHECK_THROWS_WITH_AS(validate_table(t, "bad.csv"), doctest::Contains(b.says), TableError);
    CHECK_THROWS_AS(encode_augtab(t), TableError);  // nothing invalid is written
  }
}

TEST_CASE("metadata and values that cannot be are refused: L_m, bulk density, negative power, impossible effects") {
  const std::string rows = "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n160,70,75,20,1.71,0.102\n160,70,75,50,4.28,0.256\n";
  for (const char* L : {"abc", "0", "-4", "1e-300", "1e9", "4 m"}) {
    CAPTURE(L);
    CHECK(error_of(std::string("# L_m: ") + L + "\n" + rows).find("L_m: '") != std::string::npos);
  }
  CHECK(error_of("# L_m: 0.32\n" + rows) == "");
  for (const char* rho : {"abc", "0", "-1050", "1e6", "1050 kg/m3"}) {
    CAPTURE(rho);
    CHECK(error_of(std::string("# bulk_density_kg_m3: ") + rho + "\n" + rows).find("bulk_density_kg_m3: '") !=
          std::string::npos);
  }
  CHECK(error_of("# bulk_density_kg_m3: 1050\n" + rows) == "");
  CHECK(error_of("D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n160,70,75,20,1.71,-0.102\n")
            .find("negative P_kW (-0.102) at D_mm=160, d_mm=70, s_mm=75, n_rpm=20") != std::string::npos);
  CHECK(error_of("D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n160,70,75,20,-1,0.1\n").find("negative Q_tph") != std::string::npos);
  // Effects: the line and the reason.
  CHECK(error_of("# effect: fill_level f=-3\n" + rows).find("effect 'fill_level f=-3': f must be > 0") != std::string::npos);
  CHECK(error_of("# effect: fill_level f=0\n" + rows).find("f must be > 0") != std::string::npos);
  CHECK(error_of("# effect: drive_losses eta=0 P0_kW=0.1 k_kW_per_rpm=0\n" + rows).find("eta must be > 0") !=
        std::string::npos);
  CHECK(error_of("# effect: scale_lag tau_s=-1 T_s=2\n" + rows).find("tau_s must be >= 0") != std::string::npos);
  CHECK(error_of("# effect: fill_levle f=1.1\n" + rows).find("'fill_levle' is not a catalogue effect") != std::string::npos);
  CHECK(error_of("# effect: fill_level g=1.1\n" + rows).find("effect 'fill_level g=1.1'") != std::string::npos);
  CHECK(error_of("# effect: fill_level f=1.1\n" + rows) == "");
}
