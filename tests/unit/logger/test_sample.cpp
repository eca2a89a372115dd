// The sample generator: deterministic, consistent with its DBC, and its speed steps decode back.
#include <doctest/doctest.h>

#include <cmath>

#include "auger/logger/can/candump.hpp"
#include "auger/logger/can/dbc.hpp"
#include "auger/logger/can/decoder.hpp"
#include "auger/logger/plant/sample.hpp"
#include "auger/logger/plant/plant.hpp"

using namespace auger;
using namespace auger::logger;

TEST_CASE("the sample is deterministic and decodes back to its speed steps") {
  SampleSpec spec;
  spec.steps_rpm = {30, 90};
  spec.step_s = 10.0;
  const Table table = make_sample_table(spec);
  validate_table(table, "sample");
  const std::vector<std::uint8_t> blob = encode_augtab(table);
  TableView view;
  REQUIRE(view.open(blob.data(), blob.size()) == Status::kOk);
  Estimator est;
  REQUIRE(est.open(&view) == Status::kOk);
  const SampleFiles a = make_sample(est, spec, "t.augtab");
  const SampleFiles b = make_sample(est, spec, "t.augtab");
  CHECK(a.candump == b.candump);
  const DbcDatabase db = parse_dbc(a.dbc, "conveyor.dbc");
  CHECK(db.warnings.empty());
  const PlantConfig plant = parse_plant(a.plant_toml, "plant.toml");
  CHECK(plant.table_path == "t.augtab");
  CandumpParser p;
  std::vector<DecodedSignal> d;
  double last_speed_first = 0, last_speed_second = 0;
  std::size_t frames = 0;
  p.parse_buffer(a.candump, [&](const CanFrame& f) {
    ++frames;
    const DbcMessage* m = db.find(f.id, f.extended());
    if (f.error()) return;
    REQUIRE(m != nullptr);
    decode_frame(*m, f, &d);
    if (m->name != "DriveStatus") return;
    const double t = f.ts_s - spec.start_time_s;
    if (t < 9.9) last_speed_first = d[0].physical;
    last_speed_second = d[0].physical;
  });
  CHECK(frames == a.frames);
  CHECK(p.stats().bad_lines == 0);
  CHECK(last_speed_first == doctest::Approx(30.0).epsilon(0.01));
  CHECK(last_speed_second == doctest::Approx(90.0).epsilon(0.01));
}
