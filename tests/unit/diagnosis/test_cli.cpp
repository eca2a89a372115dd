// The commands end to end: `auger make-measured` hides an effect, `auger diagnose` names it,
// writes the DESIGN.md JSON, the extended model (which the estimator loads and applies) and the
// report.
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "auger/estimator/estimator.hpp"
#include "auger/units.hpp"
#include "support.hpp"

using namespace auger;

namespace {

int run(const std::string& args) {
  const std::string cmd = std::string(AUGER_CLI) + " " + args + " > /dev/null 2>&1";
  return std::system(cmd.c_str());
}

}  // namespace

TEST_CASE("make-measured and diagnose: hidden inlet_limit named, JSON, extended model, report") {
  const std::string dir = std::string(AUGER_BINARY_DIR) + "/test_diag_cli";
  REQUIRE(std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()) == 0);
  save_table(diagnosis::test::synthetic_table(), dir + "/model.csv");
  REQUIRE(run("make-measured --table '" + dir + "/model.csv' --out '" + dir +
              "/rec.csv' --seed 7 --session-s 300 --effect 'inlet_limit n_c_rpm=70 beta=0.3'") == 0);
  REQUIRE(run("diagnose --table '" + dir + "/model.csv' --measured '" + dir + "/rec.csv' --json '" + dir +
              "/out.json' --extended '" + dir + "/ext.augtab' --report '" + dir + "/report'") == 0);
  std::ifstream in(dir + "/out.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK(j.at("cause") == "inlet_limit");
  REQUIRE(j.at("effects").size() >= 1);
  const auto& e = j.at("effects")[0];
  CHECK(e.at("name") == "inlet_limit");
  const double n_c = e.at("params").at("n_c_rpm"), beta = e.at("params").at("beta");
  CHECK(e.at("ci95").at("n_c_rpm")[0].get<double>() <= 70.0);
  CHECK(e.at("ci95").at("n_c_rpm")[1].get<double>() >= 70.0);
  CHECK(e.at("ci95").at("beta")[0].get<double>() <= 0.3);
  CHECK(e.at("ci95").at("beta")[1].get<double>() >= 0.3);
  CHECK_FALSE(e.at("evidence").get<std::string>().empty());
  for (const char* part : {"fit", "holdout"}) {
    CHECK(j.at(part).at("Q_rmse_after_tph").get<double>() < 0.3 * j.at(part).at("Q_rmse_before_tph").get<double>());
    CHECK(j.at(part).contains("P_rmse_before_kW"));
    CHECK(j.at(part).contains("P_rmse_after_kW"));
  }
  CHECK(j.at("holdout").at("fraction") == 0.3);
  CHECK(j.at("extended_model") == dir + "/ext.augtab");

  // The estimator opens the extended model and applies the fitted effect: above the knee the
  // prediction is Q_m(n_c) + beta (Q_m(n) - Q_m(n_c)), below it the base model.
  const auto blob = read_file_bytes(dir + "/ext.augtab");
  TableView view;
  REQUIRE(view.open(blob.data(), blob.size()) == Status::kOk);
  Estimator est;
  REQUIRE(est.open(&view) == Status::kOk);
  REQUIRE(est.effects().count == 1);
  Query q;
  q.outer_diameter_m = 0.16;
  q.shaft_diameter_m = 0.06;
  q.pitch_m = 0.16;
  q.speed_rad_s = rpm_to_rad_s(100.0);
  Prediction hi, knee;
  REQUIRE(est.predict(q, OutOfRange::kClamp, &hi) == Status::kOk);
  q.speed_rad_s = rpm_to_rad_s(n_c);
  REQUIRE(est.predict(q, OutOfRange::kClamp, &knee) == Status::kOk);
  CHECK(hi.flow_kg_s == doctest::Approx(knee.base_flow_kg_s + beta * (hi.base_flow_kg_s - knee.base_flow_kg_s)));
  q.speed_rad_s = rpm_to_rad_s(40.0);
  Prediction lo;
  REQUIRE(est.predict(q, OutOfRange::kClamp, &lo) == Status::kOk);
  CHECK(lo.flow_kg_s == doctest::Approx(lo.base_flow_kg_s));

  std::ifstream md(dir + "/report/report.md");
  std::stringstream ss;
  ss << md.rdbuf();
  CHECK(ss.str().find("## Cause: `inlet_limit`") != std::string::npos);
  CHECK(ss.str().find("residuals_speed.png") != std::string::npos);

  // Bad input: the message names the file and the line.
  std::ofstream bad(dir + "/bad.csv");
  bad << "t_s,n_rpm,P_kW,Q_tph\n0,60,0.3,5\n1,sixty,0.3,5\n";
  bad.close();
  const std::string cmd = std::string(AUGER_CLI) + " diagnose --table '" + dir + "/model.csv' --measured '" + dir +
                          "/bad.csv' --geometry 160,60,160 --json '" + dir + "/bad.json' 2> '" + dir + "/err.txt'";
  CHECK(std::system(cmd.c_str()) != 0);
  std::ifstream err(dir + "/err.txt");
  std::stringstream es;
  es << err.rdbuf();
  CHECK(es.str().find("bad.csv:3: field 'n_rpm'") != std::string::npos);
}
