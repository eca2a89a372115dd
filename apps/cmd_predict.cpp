// auger predict: Q and P from a table (or an extended model) at one screw over speeds.
// auger bench-predict: nanoseconds per prediction on a 4-D table.
#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <random>

#include "auger/estimator/loaded_model.hpp"
#include "auger/estimator/predict_bench.hpp"
#include "auger/estimator/table.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"
#include "cli_util.hpp"
#include "commands.hpp"

namespace auger::cli {
namespace {

struct PredictOptions {
  std::string table;
  double D_mm = 0, d_mm = 0, s_mm = 0;
  std::string n_rpm;
  std::vector<std::string> extra;  // NAME=VALUE for axes beyond D, d, s, n
  double hopper_level = 0, hours = 0, t_s = 0;
  bool clamp = false, json = false;
};

struct BenchOptions {
  std::size_t queries = 100000;
  std::size_t repeats = 7;
};

void run_predict(const PredictOptions& o) {
  const auto model = LoadedModel::load(o.table);
  const TableView& view = model->view();
  const Estimator& est = model->estimator();

  Query q;
  q.outer_diameter_m = mm_to_m(o.D_mm);
  q.shaft_diameter_m = mm_to_m(o.d_mm);
  q.pitch_m = mm_to_m(o.s_mm);
  q.hopper_level = o.hopper_level;
  q.hours = o.hours;
  q.time_s = o.t_s;
  // Every --axis must name one of the table's further axes: a misspelt name would be ignored.
  for (const std::string& kv : o.extra) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--axis '" + kv + "': not NAME=VALUE");
    std::string names;
    bool known = false;
    for (std::size_t i = 0; i < est.extra_axis_count(); ++i) {
      const std::string name = view.axis_name(est.extra_axis(i));
      known = known || kv.substr(0, eq) == name;
      names += (names.empty() ? "" : ", ") + name;
    }
    if (!known)
      throw std::invalid_argument("--axis '" + kv.substr(0, eq) + "': " + o.table + " has no such axis" +
                                  (names.empty() ? std::string(" (it has no further axes)") : " (its further axes: " + names + ")"));
  }
  for (std::size_t i = 0; i < est.extra_axis_count(); ++i) {
    const std::string name = view.axis_name(est.extra_axis(i));
    bool found = false;
    for (const std::string& kv : o.extra) {
      const auto eq = kv.find('=');
      if (eq != std::string::npos && kv.substr(0, eq) == name) {
        q.extra[i] = parse_number(kv.substr(eq + 1), "--axis " + name);
        found = true;
      }
    }
    if (!found) {
      if (view.axis_size(est.extra_axis(i)) != 1)
        throw std::runtime_error(o.table + " has an axis '" + name + "': give it with --axis " + name + "=VALUE");
      q.extra[i] = view.axis_value(est.extra_axis(i), 0);
    }
  }

  // The table's further channels as interpolated; eta_v and E are shown as the estimator
  // derives them from Q and P (with the model's effects), so they are not repeated.
  std::vector<std::size_t> others;
  for (std::size_t c = 0; c < view.channel_count(); ++c)
    if (static_cast<int>(c) != est.flow_channel() && static_cast<int>(c) != est.power_channel() &&
        !is_efficiency_channel(view.channel_name(c)))
      others.push_back(c);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  if (!o.json) {
    std::cout << std::setw(8) << "D_mm" << std::setw(8) << "d_mm" << std::setw(8) << "s_mm" << std::setw(9)
              << "n_rpm" << std::setw(11) << "Q_tph" << std::setw(11) << "P_kW" << std::setw(17) << "eta_v"
              << std::setw(21) << "E_kWh_per_t";
    for (std::size_t c : others) std::cout << std::setw(12) << view.channel_name(c);
    std::cout << "\n";
  }
  for (double n : parse_range(o.n_rpm, "--n")) {
    q.speed_rad_s = rpm_to_rad_s(n);
    Prediction p;
    const Status ps = est.predict(q, o.clamp ? OutOfRange::kClamp : OutOfRange::kRefuse, &p);
    if (ps == Status::kOutOfRange)
      throw std::runtime_error("D=" + format_number(o.D_mm) + " d=" + format_number(o.d_mm) + " s=" +
                               format_number(o.s_mm) + " mm, n=" + format_number(n) + " rpm is outside the grid of " +
                               o.table + " (use --clamp to clamp to its edge; see `auger table info`)");
    if (ps != Status::kOk) throw std::runtime_error(status_message(ps));
    nlohmann::ordered_json row = {{"D_mm", o.D_mm}, {"d_mm", o.d_mm}, {"s_mm", o.s_mm}, {"n_rpm", n},
                          {"Q_tph", kg_s_to_tph(p.flow_kg_s)}, {"P_kW", W_to_kW(p.power_W)}};
    const TableEfficiency e = efficiency_of(est, q, p);
    row["eta_v"] = json_number(e.eta_v);
    row["eta_v_std"] = json_number(e.eta_v_std);
    row["E_kWh_per_t"] = json_number(e.E_kWh_per_t);
    row["E_std_kWh_per_t"] = json_number(e.E_std_kWh_per_t);
    for (std::size_t c : others) row[view.channel_name(c)] = p.channels[c];
    if (p.clamped_axes != 0) row["clamped"] = true;
    if (o.json) {
      rows.push_back(row);
      continue;
    }
    std::cout << std::fixed << std::setprecision(1) << std::setw(8) << o.D_mm << std::setw(8) << o.d_mm << std::setw(8)
              << o.s_mm << std::setw(9) << n << std::setprecision(4) << std::setw(11) << kg_s_to_tph(p.flow_kg_s)
              << std::setw(11) << W_to_kW(p.power_W) << std::setw(17) << with_error(e.eta_v, e.eta_v_std, 3)
              << std::setw(21) << with_error(e.E_kWh_per_t, e.E_std_kWh_per_t, 4);
    for (std::size_t c : others) std::cout << std::setw(12) << p.channels[c];
    std::cout << (p.clamped_axes ? "  (clamped)" : "") << "\n";
  }
  if (o.json) std::cout << rows.dump(2) << "\n";
}

// A 4-D table of the size a sweep makes: 6 diameters x 4 shafts x 6 pitches x 13 speeds.
Table bench_table() {
  Table t;
  auto range = [](double a, double step, int n) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(a + step * i);
    return v;
  };
  t.axes = {{"D_mm", "mm", range(100, 25, 6)}, {"d_mm", "mm", range(40, 10, 4)},
            {"s_mm", "mm", range(75, 25, 6)}, {"n_rpm", "rpm", range(20, 5, 13)}};
  t.channels = {{"Q_tph", "tph"}, {"P_kW", "kW"}};
  t.metadata = {{"source", "synthetic benchmark table"}};
  for (double D : t.axes[0].values)
    for (double d : t.axes[1].values)
      for (double s : t.axes[2].values)
        for (double n : t.axes[3].values) {
          const double Q = 4.7e-8 * (D * D - d * d) * s * n;
          t.values.push_back(Q);
          t.values.push_back(0.015 * Q);
        }
  return t;
}

void run_bench(const BenchOptions& o) {
  const LoadedModel model(bench_table(), "benchmark table");
  const Estimator& est = model.estimator();
  std::mt19937_64 rng(20261214);  // fixed: the same queries every run
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Query> queries(o.queries);
  for (Query& q : queries) {
    q.outer_diameter_m = mm_to_m(100 + 125 * u(rng));
    q.shaft_diameter_m = mm_to_m(40 + 30 * u(rng));
    q.pitch_m = mm_to_m(75 + 125 * u(rng));
    q.speed_rad_s = rpm_to_rad_s(20 + 60 * u(rng));
  }
  const PredictBenchResult r = time_predictions(est, queries, o.repeats);
  double lo = r.ns_per_prediction.front(), hi = lo;
  for (double v : r.ns_per_prediction) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  std::cout << std::fixed << std::setprecision(1) << "4-D table 6x4x6x13, 2 channels: " << r.median_ns
            << " ns per prediction (median of " << o.repeats << " passes of " << o.queries
            << " random queries; min " << lo << ", max " << hi << ")\n";
}

}  // namespace

void register_predict_commands(CLI::App& app) {
  auto opts = std::make_shared<PredictOptions>();
  CLI::App* predict = app.add_subcommand("predict", "Predict Q and P from a table over speeds");
  predict->add_option("--table", opts->table, "table or extended model (.augtab or .csv)")->required();
  predict->add_option("--D", opts->D_mm, "outer screw diameter, mm")->required();
  predict->add_option("--d", opts->d_mm, "shaft diameter, mm")->required();
  predict->add_option("--s", opts->s_mm, "pitch, mm")->required();
  predict->add_option("--n", opts->n_rpm, "speed in rpm: a value or start:stop:step")->required();
  predict->add_option("--axis", opts->extra, "value of a further axis, NAME=VALUE (e.g. fill=0.8)");
  predict->add_option("--hopper-level", opts->hopper_level, "hopper level 0..1 (for effects)");
  predict->add_option("--hours", opts->hours, "operating hours (for effects)");
  predict->add_option("--t", opts->t_s, "time in s (for effects)");
  predict->add_flag("--clamp", opts->clamp, "clamp to the grid's edge instead of refusing");
  predict->add_flag("--json", opts->json, "JSON array of objects");
  predict->callback([opts] { run_predict(*opts); });

  auto bench = std::make_shared<BenchOptions>();
  CLI::App* b = app.add_subcommand("bench-predict", "Benchmark: nanoseconds per prediction on a 4-D table");
  b->add_option("--queries", bench->queries, "queries per pass")->check(CLI::PositiveNumber);
  b->add_option("--repeats", bench->repeats, "passes")->check(CLI::PositiveNumber);
  b->callback([bench] { run_bench(*bench); });
}

}  // namespace auger::cli
