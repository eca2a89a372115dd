// The table of log formats: each fixture is told by its first bytes, the candump, ASC and BLF
// twins decode to the same frames, the sample conveyor replays to the same samples from all
// three, and (where python3-can is installed) logs that python-can writes read back.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "auger/logger/can/log_formats.hpp"
#include "auger/logger/plant/replay.hpp"
#include "auger/logger/plant/sample.hpp"
#include "log_test_writers.hpp"
#include "logger_test_util.hpp"
#include "skip.hpp"

using namespace auger;
using namespace auger::logger;
using namespace auger::logger::test;

namespace {

const std::string kData = std::string(AUGER_SOURCE_DIR) + "/tests/unit/logger/data/";

std::vector<CanFrame> frames_of(const std::string& path, SourceStats* st = nullptr) {
  std::vector<CanFrame> frames;
  const SourceStats s = read_frames(path, [&](const CanFrame& f) { frames.push_back(f); });
  if (st != nullptr) *st = s;
  return frames;
}

void check_same(const std::vector<CanFrame>& a, const std::vector<CanFrame>& b, double tolerance_s = 0.0) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("frame " << i);
    if (tolerance_s == 0.0)
      CHECK(a[i].ts_s == b[i].ts_s);
    else
      CHECK(std::fabs(a[i].ts_s - b[i].ts_s) <= tolerance_s);
    CHECK(a[i].id == b[i].id);
    CHECK(int(a[i].flags) == int(b[i].flags));
    CHECK(int(a[i].len) == int(b[i].len));
    CHECK(int(a[i].channel) == int(b[i].channel));
    if (tolerance_s == 0.0) CHECK(int(a[i].marks) == int(b[i].marks));
    if (!a[i].remote()) CHECK(std::memcmp(a[i].data, b[i].data, a[i].len) == 0);
  }
}

void write_bytes(const std::string& path, const Bytes& b) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

}  // namespace

TEST_CASE("each format is told by its first bytes; the table lists them for the help texts") {
  CHECK(std::string(detect_log_format(kData + "frames.log").name) == "candump");
  CHECK(std::string(detect_log_format(kData + "frames.asc").name) == "asc");
  CHECK(std::string(detect_log_format(kData + "frames.blf").name) == "blf");
  CHECK(std::string(log_formats().back().name) == "candump");
  CHECK(log_format_list() == "candump -l log, Vector ASC, Vector BLF, python-can SQLite .db");
  CHECK_THROWS_WITH_AS(detect_log_format(kData + "missing.log"), doctest::Contains("missing.log"), std::runtime_error);
}

TEST_CASE("the candump, ASC and BLF fixtures decode to the same frames") {
  use_utc();
  const auto candump = frames_of(kData + "frames.log");
  REQUIRE(candump.size() == 7);
  SourceStats asc_stats, blf_stats;
  check_same(frames_of(kData + "frames.asc", &asc_stats), candump);
  check_same(frames_of(kData + "frames.blf", &blf_stats), candump);
  CHECK(asc_stats.bad_lines == 0);
  CHECK(blf_stats.bad_lines == 0);
  CHECK(asc_stats.frames == 7);
  CHECK(blf_stats.frames == 7);
}

TEST_CASE("the sample conveyor replays to the same samples from candump, ASC and BLF") {
  use_utc();
  ScratchDir dir("formats");
  SampleSpec spec;
  spec.steps_rpm = {40, 80};
  spec.step_s = 15.0;
  write_sample(dir.path, "", spec);
  const auto frames = frames_of(dir.file("conveyor.log"));
  REQUIRE(frames.size() > 500);
  write_text(dir.file("conveyor.asc"), asc_of(frames));
  write_bytes(dir.file("conveyor.blf"), blf_of(frames));
  std::vector<std::vector<Sample>> samples;
  for (const char* log : {"conveyor.log", "conveyor.asc", "conveyor.blf"}) {
    INFO(log);
    PlantRuntime plant(load_plant(dir.file("plant.toml")));
    const std::string db = dir.file(std::string(log) + ".sqlite");
    Store store(db);
    const ReplaySummary s = replay_file(dir.file(log), &store, &plant, ReplayOptions{});
    store.close();
    CHECK(s.frames == frames.size());
    CHECK(s.bad_lines == 0);
    CHECK(s.pipeline.error_frames == 2);
    CHECK(s.suggestion_status == Status::kOk);
    samples.push_back(read_samples(db));
  }
  REQUIRE(samples[0].size() > 100);
  for (std::size_t k = 1; k < samples.size(); ++k) {
    REQUIRE(samples[k].size() == samples[0].size());
    for (std::size_t i = 0; i < samples[0].size(); ++i) {
      const Sample &a = samples[0][i], &b = samples[k][i];
      INFO("format " << k << " sample " << i);
      CHECK(a.t_s == b.t_s);
      for (const auto m : {&Sample::n_rpm, &Sample::P_kW, &Sample::Q_tph, &Sample::Q_pred_tph, &Sample::P_pred_kW,
                           &Sample::Q_resid_tph, &Sample::P_resid_kW, &Sample::n_suggested_rpm}) {
        CHECK((a.*m == b.*m || (std::isnan(a.*m) && std::isnan(b.*m))));
      }
    }
  }
}

TEST_CASE("BLF and ASC logs that python-can writes read back" * doctest::test_suite("may_skip")) {
  std::string python;
  for (const char* py : {"python3", "/usr/bin/python3"}) {
    if (std::system((std::string(py) + " -c 'import can' >/dev/null 2>&1").c_str()) == 0) {
      python = py;
      break;
    }
  }
  if (python.empty()) return auger::test::skip("python3-can is not installed (Debian: python3-can)");
  use_utc();
  ScratchDir dir("python-can");
  // The frames of the fixture, from a start on a whole millisecond: python-can writes the start
  // to the millisecond and the times after it.
  const std::string script = dir.file("write.py");
  write_text(script,
             "import can, sys\n"
             "t0 = 1765000000.125\n"
             "msgs = [\n"
             "  can.Message(timestamp=t0 + 0.001234, arbitration_id=0x123, is_extended_id=False, data=bytes(range(1, 9))),\n"
             "  can.Message(timestamp=t0 + 0.0025, arbitration_id=0x1ABCDEF0, is_extended_id=True, data=b'\\xa1\\xb2\\xc3'),\n"
             "  can.Message(timestamp=t0 + 0.003, arbitration_id=0x321, is_extended_id=False, is_remote_frame=True, dlc=4),\n"
             "  can.Message(timestamp=t0 + 0.004, is_error_frame=True, is_extended_id=False),\n"
             "  can.Message(timestamp=t0 + 0.005, arbitration_id=0x7FF, is_extended_id=False, data=b''),\n"
             "  can.Message(timestamp=t0 + 0.006789, arbitration_id=0xAB, is_extended_id=False, data=b'\\xde\\xad'),\n"
             "  can.Message(timestamp=t0 + 0.007, arbitration_id=0x456, is_extended_id=False, is_fd=True, bitrate_switch=True, data=bytes(range(1, 13))),\n"
             "]\n"
             "for name, cls in (('py.blf', can.BLFWriter), ('py.asc', can.ASCWriter)):\n"
             "    w = cls(sys.argv[1] + '/' + name)\n"
             "    w.log_event('start', t0)  # the measurement starts at t0, not at the first frame\n"
             "    for m in msgs: w.on_message_received(m)\n"
             "    w.stop()\n");
  REQUIRE(std::system(("TZ=UTC " + python + " " + script + " " + dir.path).c_str()) == 0);
  // The candump twin, 0.125 s later than the fixture.
  std::vector<CanFrame> expected = frames_of(kData + "frames.log");
  for (CanFrame& f : expected) f.ts_s += 0.125;
  for (const char* log : {"py.blf", "py.asc"}) {
    INFO(log);
    SourceStats st;
    const auto got = frames_of(dir.file(log), &st);
    CHECK(st.bad_lines == 0);
    check_same(got, expected, 2e-6);  // python-can computes its ns from float seconds
  }
}
