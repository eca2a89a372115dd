// Sweeps with a closed-form case runner: the grid, the table it makes, resuming after a stop
// without running a finished case again, shards joined by merge, and bad sweep files.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "analytic_runner.hpp"
#include "auger/estimator/table.hpp"

using namespace auger;
using namespace auger::dem;

namespace {

const std::string kDir = std::string(AUGER_BINARY_DIR) + "/sweep_test_";

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = kDir + name;
  std::ofstream(path) << text;
  return path;
}

const char* kSpec =
    "[sweep]\nname = \"t\"\nL_m = 4.0\n"
    "[grid]\nD_mm = [200, 150]\nd_mm = [60]\ns_mm = [100, 200]\nn_rpm = [20, 50, 80]\n"
    "[case]\nkind = \"analytic\"\n";

void clean(const std::string& out) {
  std::remove(out.c_str());
  std::remove((out.substr(0, out.rfind('.')) + ".csv").c_str());
  std::remove((out.substr(0, out.rfind('.')) + ".partial.csv").c_str());
}

}  // namespace

TEST_CASE("the grid: axes sorted, cases row-major over D, d, s, n") {
  const SweepSpec spec = load_sweep(write_file("grid.toml", kSpec));
  CHECK(spec.D_mm == std::vector<double>{150, 200});
  const auto cases = sweep_cases(spec);
  REQUIRE(cases.size() == 12);
  CHECK(cases[0].D_mm == 150);
  CHECK(cases[1].n_rpm == 50);
  CHECK(cases[3].s_mm == 200);
  CHECK(cases[6].D_mm == 200);
  CHECK(cases[11].index == 11);
  CHECK(spec.case_kind == "analytic");
}

TEST_CASE("the grid: an axis given as a range start:stop:step") {
  const SweepSpec spec = load_sweep(write_file(
      "range.toml", "[sweep]\nname = \"r\"\n[grid]\nD_mm = [150]\nd_mm = [60]\ns_mm = \"100:200:50\"\n"
                    "n_rpm = \"20:80:10\"\n[case]\nkind = \"analytic\"\n"));
  CHECK(spec.s_mm == std::vector<double>{100, 150, 200});
  CHECK(spec.n_rpm == std::vector<double>{20, 30, 40, 50, 60, 70, 80});
  CHECK_THROWS_WITH(load_sweep(write_file("range2.toml", "[sweep]\nname = \"r\"\n[grid]\nD_mm = [150]\n"
                                                         "d_mm = [60]\ns_mm = [100]\nn_rpm = \"80:20:10\"\n"
                                                         "[case]\nkind = \"analytic\"\n")),
                    doctest::Contains("range2.toml:7: [grid] n_rpm: '80:20:10' is not a range"));
}

TEST_CASE("a full sweep writes the table and its CSV with every case's result and provenance") {
  const SweepSpec spec = load_sweep(write_file("full.toml", kSpec));
  SweepOptions o;
  o.output = kDir + "full.augtab";
  o.engine_version = "test";
  o.created = "2026-12-14";
  o.bulk_density_kg_m3 = 1050;
  clean(o.output);
  std::ostringstream progress;
  SweepSpec with_provenance = spec;
  with_provenance.provenance = "psi 0.9 and c0 5.5 fitted by the paper";
  const SweepReport r = run_sweep(with_provenance, test::analytic_case, o, progress);
  CHECK(r.run == 12);
  CHECK(r.table_written);
  const Table t = load_table(o.output);
  CHECK(load_table(kDir + "full.csv").values == t.values);
  CHECK(t.meta("L_m") == "4");
  CHECK(t.meta("source") == "auger-dem sweep t");
  CHECK(t.meta("created") == "2026-12-14");
  CHECK(t.meta("engine_version") == "test");
  CHECK(t.meta("bulk_density_kg_m3") == "1050");
  CHECK(t.meta("provenance") == "psi 0.9 and c0 5.5 fitted by the paper");
  for (const SweepCase& c : sweep_cases(spec)) {
    const CaseResult want = test::analytic_case(spec, c, progress);
    CHECK(t.at(c.index, static_cast<std::size_t>(t.find_channel("Q_tph"))) == want.Q_tph);
    CHECK(t.at(c.index, static_cast<std::size_t>(t.find_channel("P_std_kW"))) == want.P_std_kW);
    CHECK(t.at(c.index, static_cast<std::size_t>(t.find_channel("run_s"))) == want.run_s);
    CHECK(t.at(c.index, static_cast<std::size_t>(t.find_channel("eta_v"))) == want.eta_v);
    CHECK(t.at(c.index, static_cast<std::size_t>(t.find_channel("eta_v_std"))) == want.eta_v_std);
    CHECK(t.at(c.index, static_cast<std::size_t>(t.find_channel("E_kWh_per_t"))) == want.E_kWh_per_t);
    CHECK(t.at(c.index, static_cast<std::size_t>(t.find_channel("E_std_kWh_per_t"))) == want.E_std_kWh_per_t);
  }
  CHECK(progress.str().find("ETA") != std::string::npos);
}

TEST_CASE("a stopped sweep goes on where it stopped; finished cases are not run again") {
  const SweepSpec spec = load_sweep(write_file("resume.toml", kSpec));
  SweepOptions o;
  o.output = kDir + "resume.augtab";
  clean(o.output);
  std::ostringstream progress;
  int calls = 0;
  const CaseRunner stops_after_5 = [&](const SweepSpec& s, const SweepCase& c, std::ostream& p) {
    if (++calls > 5) throw std::runtime_error("stopped");
    return test::analytic_case(s, c, p);
  };
  CHECK_THROWS_WITH(run_sweep(spec, stops_after_5, o, progress), "stopped");
  CHECK_FALSE(std::ifstream(o.output).good());
  std::vector<std::size_t> ran;
  const CaseRunner records = [&](const SweepSpec& s, const SweepCase& c, std::ostream& p) {
    ran.push_back(c.index);
    return test::analytic_case(s, c, p);
  };
  const SweepReport r = run_sweep(spec, records, o, progress);
  CHECK(r.resumed == 5);
  CHECK(r.run == 7);
  CHECK(ran.front() == 5);
  // The same table as an uninterrupted sweep.
  SweepOptions whole;
  whole.output = kDir + "whole.augtab";
  clean(whole.output);
  run_sweep(spec, test::analytic_case, whole, progress);
  CHECK(load_table(o.output).values == load_table(whole.output).values);
  // Running again runs nothing and writes the same table.
  ran.clear();
  CHECK(run_sweep(spec, records, o, progress).run == 0);
  CHECK(ran.empty());
}

TEST_CASE("a sweep whose first case stopped starts afresh, even from an edited sweep file") {
  const SweepSpec a = load_sweep(write_file("first.toml", kSpec));
  std::string edited = kSpec;
  edited.replace(edited.find("[20, 50, 80]"), 12, "[20, 50, 90]");
  const SweepSpec b = load_sweep(write_file("first_edited.toml", edited));
  SweepOptions o;
  o.output = kDir + "first.augtab";
  clean(o.output);
  std::ostringstream progress;
  const CaseRunner fails = [](const SweepSpec&, const SweepCase&, std::ostream&) -> CaseResult {
    throw std::runtime_error("unstable");
  };
  CHECK_THROWS_WITH(run_sweep(a, fails, o, progress), "unstable");  // leaves a journal of its header only
  const SweepReport r = run_sweep(b, test::analytic_case, o, progress);
  CHECK(r.resumed == 0);
  CHECK(r.run == 12);
  CHECK(load_table(o.output).axes[3].values.back() == 90.0);
}

TEST_CASE("shards deal the cases out; merge joins them into the full table") {
  const SweepSpec spec = load_sweep(write_file("shard.toml", kSpec));
  std::ostringstream progress;
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < 3; ++i) {
    SweepOptions o;
    o.shard = parse_shard(std::to_string(i) + "/3");
    o.output = kDir + "shard" + std::to_string(i) + ".csv";
    std::remove(o.output.c_str());
    const SweepReport r = run_sweep(spec, test::analytic_case, o, progress);
    CHECK(r.cases == 4);
    CHECK_FALSE(r.table_written);
    parts.push_back(o.output);
  }
  SweepOptions whole;
  whole.output = kDir + "shard_whole.augtab";
  clean(whole.output);
  run_sweep(spec, test::analytic_case, whole, progress);
  CHECK(merge_table_files(parts).values == load_table(whole.output).values);
  SweepOptions binary;
  binary.shard = parse_shard("0/3");
  binary.output = kDir + "shard.augtab";
  CHECK_THROWS_WITH(run_sweep(spec, test::analytic_case, binary, progress), doctest::Contains("partial table, which is CSV"));
}

TEST_CASE("a journal from another sweep file is refused, not mixed in") {
  const SweepSpec a = load_sweep(write_file("a.toml", kSpec));
  std::string other = kSpec;
  other.replace(other.find("[20, 50, 80]"), 12, "[20, 50, 90]");
  const SweepSpec b = load_sweep(write_file("b.toml", other));
  SweepOptions o;
  o.output = kDir + "mixed.augtab";
  clean(o.output);
  std::ostringstream progress;
  int calls = 0;
  const CaseRunner one = [&](const SweepSpec& s, const SweepCase& c, std::ostream& p) {
    if (++calls > 1) throw std::runtime_error("stopped");
    return test::analytic_case(s, c, p);
  };
  CHECK_THROWS(run_sweep(a, one, o, progress));
  CHECK_THROWS_WITH(run_sweep(b, test::analytic_case, o, progress), doctest::Contains("another sweep file"));
}

TEST_CASE("bad sweep files and shards get messages that say where") {
  auto error = [](const std::string& name, const std::string& text) {
    try {
      load_sweep(write_file(name, text));
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(error("e1.toml", "[sweep]\nname = \"x\"\n[case]\nkind = \"k\"\n").find("missing [grid]") != std::string::npos);
  const std::string bad_key = error("e2.toml", std::string(kSpec) + "[grid2]\n");
  CHECK(bad_key.find("unknown key 'grid2'") != std::string::npos);
  const std::string text_value =
      error("e3.toml", "[sweep]\nname = \"x\"\n[grid]\nD_mm = [150]\nd_mm = [60]\ns_mm = [\"a\"]\nn_rpm = [20]\n[case]\nkind = \"k\"\n");
  CHECK(text_value.find("e3.toml:6") != std::string::npos);
  CHECK(text_value.find("s_mm") != std::string::npos);
  const std::string shaft =
      error("e4.toml", "[sweep]\nname = \"x\"\n[grid]\nD_mm = [150]\nd_mm = [160]\ns_mm = [100]\nn_rpm = [20]\n[case]\nkind = \"k\"\n");
  CHECK(shaft.find("not below outer diameter") != std::string::npos);
  CHECK(error("e5.toml", "[sweep]\nname = \"x\"\nprovenance = 4\n[grid]\nD_mm = [150]\nd_mm = [60]\ns_mm = [100]\n"
                         "n_rpm = [20]\n[case]\nkind = \"k\"\n")
            .find("e5.toml:3: [sweep] provenance must be a string") != std::string::npos);
  CHECK(load_sweep(write_file("e6.toml", "[sweep]\nname = \"x\"\nprovenance = \"fitted\"\n[grid]\nD_mm = [150]\n"
                                         "d_mm = [60]\ns_mm = [100]\nn_rpm = [20]\n[case]\nkind = \"k\"\n"))
            .provenance == "fitted");
  CHECK_THROWS_AS(parse_shard("3/3"), std::invalid_argument);
  CHECK_THROWS_AS(parse_shard("a/3"), std::invalid_argument);
  CHECK(parse_shard("2/5").count == 5);
}
