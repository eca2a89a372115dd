// Replay end to end: the sample conveyor through the plant file into the database, checked
// against the effects the sample was made with; bad lines; python-can databases as input.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "auger/logger/plant/replay.hpp"
#include "auger/logger/plant/sample.hpp"
#include "auger/units.hpp"
#include "logger_test_util.hpp"

using namespace auger;
using namespace auger::logger;
using auger::logger::test::ScratchDir;

TEST_CASE("the sample conveyor replays into measured vs predicted, residuals that show its effects, and a suggestion") {
  ScratchDir dir("replay");
  SampleSpec spec;
  spec.steps_rpm = {40, 80, 100};
  spec.step_s = 20.0;
  write_sample(dir.path, "", spec);
  PlantRuntime plant(load_plant(dir.file("plant.toml")));
  const std::string db = dir.file("out.sqlite");
  ReplaySummary summary;
  std::ostringstream printed;
  {
    Store store(db);
    ReplayOptions o;
    o.pipeline.out = &printed;
    summary = replay_file(dir.file("conveyor.log"), &store, &plant, o);
    store.close();
  }
  CHECK(summary.bad_lines == 0);
  CHECK(summary.pipeline.error_frames == 2);
  CHECK(summary.monitor.unknown_ids == 0);
  CHECK(summary.monitor.bad_values == 0);
  CHECK(printed.str().find("Q_pred") != std::string::npos);
  REQUIRE(summary.suggestion_status == Status::kOk);

  // The drive_losses effect of the sample: P - P_pred = P_pred (1/eta - 1) + P0 at steady speed.
  const auto samples = read_samples(db);
  REQUIRE(samples.size() > 500);
  double sum_err = 0.0, sum_q = 0.0;
  int n = 0;
  for (const Sample& s : samples) {
    const double t = s.t_s - spec.start_time_s;
    const double into_step = std::fmod(t, spec.step_s);
    if (into_step < spec.tau_s + 5.0 * spec.T_s || !std::isfinite(s.Q_resid_tph)) continue;  // steady
    const double expected = s.P_pred_kW * (1.0 / spec.eta - 1.0) + spec.P0_kW;
    sum_err += s.P_resid_kW - expected;
    sum_q += s.Q_resid_tph;
    ++n;
  }
  REQUIRE(n > 200);
  CHECK(std::fabs(sum_err / n) < 0.005);  // kW, noise 0.01 kW per sample
  CHECK(std::fabs(sum_q / n) < 0.01);     // t/h: the delay is aligned, the scale is calibrated

  // The suggestion is the least-energy speed for the required flow: at that speed the table's
  // flow is the required one (P/Q rises with n in the sample table).
  double q = 0, p = 0;
  REQUIRE(plant.monitor().predict(summary.suggestion.speed_rad_s, 0, 0, 0, &q, &p));
  CHECK(q == doctest::Approx(plant.plant().required_flow_kg_s).epsilon(1e-4));

  const StoreSummary st = summarize_store(db, 5, 20);
  CHECK(st.frames == summary.frames);
  CHECK(st.error_frames == 2);
  CHECK(st.samples == samples.size());
  bool config = false, warning = false, p_band = false;
  for (const Event& e : st.latest_events) {
    config = config || e.kind == "config";
    warning = warning || e.kind == "error_warning";
    p_band = p_band || e.kind == "P_out_of_band";
  }
  CHECK(config);
  CHECK(warning);
  CHECK(p_band);
  bool have_d = false;
  for (const auto& kv : st.plant) have_d = have_d || (kv.first == "D_mm" && kv.second == "160");
  CHECK(have_d);
}

TEST_CASE("bad lines are counted with line numbers and the replay goes on; python-can logs replay too") {
  ScratchDir dir("replay");
  const std::string log = dir.file("x.log");
  auger::logger::test::write_text(log,
                                  "(1.000000) can0 100#01\n"
                                  "(1.000000) can0 100#01\n"
                                  "not a frame\n"
                                  "(0.500000) can0 1ABCDEF0#0102030405060708\n"
                                  "(2.000000) can0 20000040#0000000000000000\n"
                                  "(3.000000) can0 100##1" + std::string(128, 'A') + "\n");
  const std::string db = dir.file("raw.sqlite");
  ReplaySummary s;
  {
    Store store(db);
    s = replay_file(log, &store, nullptr, ReplayOptions{});
    store.close();
  }
  CHECK(s.frames == 5);
  CHECK(s.bad_lines == 1);
  CHECK(s.duplicates == 1);
  CHECK(s.backward == 1);
  REQUIRE(s.issues.size() == 3);
  CHECK(s.issues[1].line == 3);
  CHECK(s.pipeline.error_frames == 1);
  std::ostringstream out;
  print_replay_summary(s, out);
  CHECK(out.str().find("line 3:") != std::string::npos);

  // Our database is a python-can log: replay it as one.
  const std::string again = dir.file("again.sqlite");
  Store store2(again);
  const ReplaySummary s2 = replay_file(db, &store2, nullptr, ReplayOptions{});
  store2.close();
  CHECK(s2.frames == 5);
  CHECK(s2.bad_rows == 0);
  const StoreSummary a = summarize_store(db, 0, 0), b = summarize_store(again, 0, 0);
  CHECK(a.frames == b.frames);
  CHECK(a.error_frames == b.error_frames);
  CHECK(a.first_t_s == b.first_t_s);
}

TEST_CASE("real-time pacing follows the time stamps") {
  ScratchDir dir("replay");
  const std::string log = dir.file("rt.log");
  auger::logger::test::write_text(log, "(10.000000) can0 100#01\n(10.300000) can0 100#02\n(10.300000) can0 100#03\n"
                                       "(11.000000) can0 100#04\n");
  // An injected clock that only moves when the replay waits on it: the waits are exactly the
  // time stamps' steps over the rate, whatever the machine's load.
  using Clock = std::chrono::steady_clock;
  for (const double rate : {1.0, 2.0}) {
    Store store(dir.file("rt" + std::to_string(static_cast<int>(rate)) + ".sqlite"));
    const Clock::time_point start{};
    Clock::time_point t = start;
    std::vector<double> waits_s;
    ReplayOptions o;
    o.realtime = true;
    o.rate = rate;
    o.now = [&] { return t; };
    o.sleep_until = [&](Clock::time_point until) {
      CHECK(until > t);
      waits_s.push_back(std::chrono::duration<double>(until - start).count());
      t = until;
    };
    const ReplaySummary s = replay_file(log, &store, nullptr, o);
    store.close();
    INFO("rate " << rate);
    CHECK(s.frames == 4);
    // The replay sleeps in slices of at most 0.1 s (to commit and to see a stop), ending on each
    // frame's due time; frame 3 shares frame 2's stamp: no wait for it.
    REQUIRE(!waits_s.empty());
    std::vector<double> ends;  // where a slice ends on a due time
    for (std::size_t k = 0; k < waits_s.size(); ++k) {
      CHECK(waits_s[k] - (k ? waits_s[k - 1] : 0.0) <= 0.1 + 1e-9);
      if (k + 1 == waits_s.size() || std::abs(waits_s[k] - 0.3 / rate) < 1e-9) ends.push_back(waits_s[k]);
    }
    REQUIRE(ends.size() == 2);
    CHECK(ends[0] == doctest::Approx(0.3 / rate).epsilon(1e-9));
    CHECK(ends[1] == doctest::Approx(1.0 / rate).epsilon(1e-9));
    CHECK(s.wall_s == doctest::Approx(1.0 / rate).epsilon(1e-9));
  }
  // The real clock: never faster than the time stamps (a lower bound only: no wall-clock limit).
  Store store(dir.file("rt.sqlite"));
  ReplayOptions o;
  o.realtime = true;
  o.rate = 4.0;
  const ReplaySummary s = replay_file(log, &store, nullptr, o);
  CHECK(s.wall_s >= 0.25);
}

TEST_CASE("a second replay into the same database resumes after the stored frames, never duplicates") {
  ScratchDir dir("replay");
  SampleSpec spec;
  spec.steps_rpm = {40, 80};
  spec.step_s = 20.0;
  write_sample(dir.path, "", spec);
  const std::string db = dir.file("twice.sqlite");
  ReplaySummary first, second;
  {
    PlantRuntime plant(load_plant(dir.file("plant.toml")));
    Store store(db);
    first = replay_file(dir.file("conveyor.log"), &store, &plant, ReplayOptions{});
    store.close();
  }
  const std::size_t samples_once = read_samples(db).size();
  const StoreSummary once = summarize_store(db, 0, 0);
  {
    PlantRuntime plant(load_plant(dir.file("plant.toml")));
    Store store(db);
    second = replay_file(dir.file("conveyor.log"), &store, &plant, ReplayOptions{});
    store.close();
  }
  CHECK(second.resumed);
  CHECK(second.frames == 0);
  CHECK(second.pipeline.skipped == first.frames);
  CHECK(read_samples(db).size() == samples_once);
  CHECK(summarize_store(db, 0, 0).frames == once.frames);
  CHECK(summarize_store(db, 0, 0).events == once.events);
  std::ostringstream text;
  print_replay_summary(second, text);
  CHECK(text.str().find("were not stored again") != std::string::npos);

  // Half a log first (as after kill -9), then the whole: the result is one replay's.
  const std::string log = dir.file("conveyor.log");
  const std::string half_log = dir.file("half.log");
  {
    std::ifstream in(log);
    std::ofstream out(half_log);
    std::string line;
    std::size_t n = 0;
    while (std::getline(in, line) && n++ < first.frames / 2) out << line << "\n";
  }
  const std::string db2 = dir.file("resumed.sqlite");
  {
    PlantRuntime plant(load_plant(dir.file("plant.toml")));
    Store store(db2);
    replay_file(half_log, &store, &plant, ReplayOptions{});
    store.close();
  }
  {
    PlantRuntime plant(load_plant(dir.file("plant.toml")));
    Store store(db2);
    const ReplaySummary rest = replay_file(log, &store, &plant, ReplayOptions{});
    store.close();
    CHECK(rest.resumed);
    CHECK(rest.frames + rest.pipeline.skipped == first.frames);
  }
  CHECK(summarize_store(db2, 0, 0).frames == once.frames);
  CHECK(read_samples(db2).size() == samples_once);

  // Refusing instead of resuming, when asked.
  Store store(db);
  ReplayOptions refuse;
  refuse.resume = false;
  std::string refused;
  try {
    replay_file(log, &store, nullptr, refuse);
  } catch (const StoreError& e) {
    refused = e.what();
  }
  CHECK(refused.find("would store them twice") != std::string::npos);
}

TEST_CASE("a realtime replay paces a leap of the time stamps briefly and stops cleanly on request") {
  // On an injected clock that moves only when the replay sleeps: what is checked is how long the
  // replay chose to wait, not how fast the machine was.
  using Clock = std::chrono::steady_clock;
  ScratchDir dir("replay");
  Clock::time_point t{};
  auto injected = [&t](ReplayOptions* o) {
    o->realtime = true;
    o->now = [&t] { return t; };
    o->sleep_until = [&t](Clock::time_point until) { t = until; };
  };
  const std::string log = dir.file("leap.log");
  auger::logger::test::write_text(log, "(10.000000) can0 100#01\n(1210.000000) can0 100#02\n(10.100000) can0 100#03\n");
  {
    Store store(dir.file("leap.sqlite"));
    ReplayOptions o;
    injected(&o);
    const ReplaySummary s = replay_file(log, &store, nullptr, o);
    CHECK(s.frames == 3);
    // The leap of 1200 s costs kMaxRealtimePause_s, the step back nothing.
    CHECK(s.wall_s == doctest::Approx(kMaxRealtimePause_s).epsilon(1e-9));
  }
  // A stop while pacing the 3.9 s step to the third frame: what was read is committed, the
  // summary says so, and the replay stops within one sleep slice of the request.
  const std::string slow = dir.file("slow.log");
  auger::logger::test::write_text(slow, "(10.000000) can0 100#01\n(10.100000) can0 100#02\n(14.000000) can0 100#03\n");
  std::atomic<bool> stop{false};
  ReplaySummary s;
  {
    Store store(dir.file("slow.sqlite"));
    ReplayOptions o;
    injected(&o);
    t = Clock::time_point{};
    o.sleep_until = [&](Clock::time_point until) {
      t = until;
      if (t - Clock::time_point{} >= std::chrono::milliseconds(800)) stop = true;
    };
    o.stop = &stop;
    s = replay_file(slow, &store, nullptr, o);
    store.close();
  }
  CHECK(s.interrupted);
  CHECK(s.frames == 2);
  CHECK(s.wall_s >= 0.8);
  CHECK(s.wall_s <= 0.8 + 0.1 + 1e-9);  // the stop is seen at the next slice of at most 100 ms
  CHECK(summarize_store(dir.file("slow.sqlite"), 0, 0).frames == 2);
}
