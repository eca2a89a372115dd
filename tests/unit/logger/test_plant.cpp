// Plant files: a full example, relative paths, and errors that name file, line and key.
#include <doctest/doctest.h>

#include <string>

#include "auger/logger/plant/plant.hpp"
#include "auger/units.hpp"

using namespace auger::logger;

namespace {

const std::string kPlant = R"(name = "test"
dbc = "bus.dbc"
table = "../tables/t.augtab"

[geometry]
D_mm = 160
d_mm = 60.0
s_mm = 160
L_m = 4.0

[operation]
required_flow_tph = 3.6
min_speed_rpm = 20
max_speed_rpm = 120

[signals]
speed = "Drive.Speed"
torque = "Drive.Torque"
flow = "Scale.Flow"

[monitor]
flow_delay_s = 2.5
Q_band_tph = 0.36
P_band_kW = 0.2

[suggestion]
send = true
signal = "Cmd.Speed"
)";

std::string error_of(const std::string& text) {
  try {
    parse_plant(text, "dir/plant.toml");
  } catch (const PlantError& e) {
    return e.what();
  }
  return "no error";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t i = s.find(from);
  REQUIRE(i != std::string::npos);
  return s.replace(i, from.size(), to);
}

}  // namespace

TEST_CASE("a plant file in SI, with paths relative to the plant file") {
  const PlantConfig p = parse_plant(kPlant, "dir/plant.toml");
  CHECK(p.name == "test");
  CHECK(p.dbc_path == "dir/bus.dbc");
  CHECK(p.table_path == "dir/../tables/t.augtab");
  CHECK(p.outer_diameter_m == doctest::Approx(0.160));
  CHECK(p.shaft_diameter_m == doctest::Approx(0.060));
  CHECK(p.length_m == 4.0);
  CHECK(p.required_flow_kg_s == doctest::Approx(1.0));  // 3.6 t/h
  CHECK(p.min_speed_rad_s == doctest::Approx(auger::rpm_to_rad_s(20)));
  CHECK(p.speed.message == "Drive");
  CHECK(p.speed.signal == "Speed");
  CHECK(p.speed.line == 17);
  CHECK(p.power.empty());
  CHECK(p.torque.text() == "Drive.Torque");
  CHECK(p.flow_delay_s == 2.5);
  CHECK(p.flow_band_kg_s == doctest::Approx(0.1));
  CHECK(p.power_band_W == doctest::Approx(200.0));
  CHECK(p.send_suggestion);
  CHECK(p.suggestion_signal.text() == "Cmd.Speed");
  CHECK(parse_plant(replace(kPlant, "table = \"../tables/t.augtab\"", "table = \"/abs/t.augtab\""), "dir/p.toml")
            .table_path == "/abs/t.augtab");
}

TEST_CASE("errors name the file, the line and the key") {
  CHECK(error_of(replace(kPlant, "D_mm = 160", "D_mm = \"big\"")) == "dir/plant.toml:6: geometry.D_mm: must be a number");
  CHECK(error_of(replace(kPlant, "D_mm = 160", "D_mm = -1")).find("dir/plant.toml:6: geometry.D_mm: must be greater") == 0);
  CHECK(error_of(replace(kPlant, "d_mm = 60.0", "d_mm = 200.0")).find("dir/plant.toml:7: geometry.d_mm:") == 0);
  CHECK(error_of(replace(kPlant, "max_speed_rpm = 120", "max_speed_rpm = 10")).find("plant.toml:14: operation.max_speed_rpm") != std::string::npos);
  CHECK(error_of(replace(kPlant, "speed = \"Drive.Speed\"", "speed = \"DriveSpeed\"")) ==
        "dir/plant.toml:17: signals.speed: must be \"Message.Signal\" (is \"DriveSpeed\")");
  CHECK(error_of(replace(kPlant, "flow = \"Scale.Flow\"", "")) == "dir/plant.toml: signals.flow: missing (\"Message.Signal\")");
  CHECK(error_of(replace(kPlant, "torque = \"Drive.Torque\"", "")).find("needs power, or torque") != std::string::npos);
  CHECK(error_of(replace(kPlant, "table = \"../tables/t.augtab\"", "")) == "dir/plant.toml: table: missing (a string is required)");
  CHECK(error_of(replace(kPlant, "send = true", "send = 1")).find("dir/plant.toml:27: suggestion.send") == 0);
  CHECK(error_of("name = \"x\"\n[geometry\n").find("dir/plant.toml:2:") == 0);  // TOML syntax
  CHECK_THROWS_WITH_AS(load_plant("/nonexistent/p.toml"), doctest::Contains("p.toml"), PlantError);
}

TEST_CASE("unknown keys and misspelt sections of a plant file are refused, naming them") {
  CHECK(error_of(replace(kPlant, "flow_delay_s = 2.5", "flow_dealy_s = 2.5")).find("dir/plant.toml:22: unknown key 'flow_dealy_s' in [monitor]") == 0);
  CHECK(error_of(replace(kPlant, "[monitor]", "[monitr]")).find("dir/plant.toml:21: unknown key 'monitr' (a section) in the top level") == 0);
  CHECK(error_of(replace(kPlant, "name = \"test\"", "nmae = \"test\"")).find("unknown key 'nmae'") != std::string::npos);
  CHECK(error_of(replace(kPlant, "[geometry]", "geometry = 3\n[geometry2]")).find("unknown key 'geometry2'") != std::string::npos);
}

TEST_CASE("plant times outside their documented limits are refused with file, line and key") {
  const std::string m = "flow_delay_s = 2.5";
  CHECK(error_of(replace(kPlant, m, m + "\nsample_period_s = 1e-9")).find("dir/plant.toml:23: monitor.sample_period_s: must be within") == 0);
  CHECK(error_of(replace(kPlant, m, m + "\nsample_period_s = 1e9")).find("monitor.sample_period_s: must be within") != std::string::npos);
  CHECK(error_of(replace(kPlant, m, m + "\nstale_s = 1e9")).find("dir/plant.toml:23: monitor.stale_s: must be within") == 0);
  CHECK(error_of(replace(kPlant, m, m + "\nstale_s = nan")).find("monitor.stale_s: must be finite") != std::string::npos);
  CHECK(error_of(replace(kPlant, m, m + "\nsample_period_s = 0.001\nstale_s = 1000")).find("monitor.stale_s: must be at most 100000 sample periods") != std::string::npos);
  CHECK(error_of(replace(kPlant, m, "flow_delay_s = 1e7")).find("monitor.flow_delay_s: must be within") != std::string::npos);
  CHECK(error_of(replace(kPlant, m, m + "\nsmoothing_s = inf")).find("monitor.smoothing_s: must be finite") != std::string::npos);
  CHECK(error_of(replace(kPlant, "send = true", "send = true\nperiod_s = 1e-12")).find("suggestion.period_s: must be within") != std::string::npos);
  CHECK(error_of(replace(kPlant, m, m + "\nsample_period_s = 0.001\nstale_s = 2")) == "no error");
}

TEST_CASE("a NUL byte in a plant file is refused before the TOML parser sees it") {
  std::string text = kPlant;
  text[text.find("speed = \"")] = '\0';
  CHECK(error_of(text).find("dir/plant.toml:17: a NUL byte") == 0);
}

TEST_CASE("a table header that starts with neither a key nor a quote is refused before toml++ sees it") {
  CHECK(error_of(replace(kPlant, "[monitor]", "[,monitor]")).find("dir/plant.toml:21: a table header must start with a key") == 0);
  CHECK(error_of(replace(kPlant, "[monitor]", "[[ =monitor]]")).find("dir/plant.toml:21: a table header") == 0);
}

TEST_CASE("bytes that are not UTF-8 are refused before toml++ sees them, in a string or a comment too") {
  const std::string comment = replace(kPlant, "[monitor]", "[monitor]  # ");
  for (const std::string bad : {"\xC3", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82", "\xFF", "\x80"}) {
    INFO("bytes " << bad.size());
    CHECK(error_of(replace(comment, "[monitor]  # ", "[monitor]  # " + bad)).find("dir/plant.toml:21: not UTF-8") == 0);
    CHECK(error_of(replace(kPlant, "speed = \"", "speed = \"" + bad)).find("dir/plant.toml:17: not UTF-8") == 0);
  }
  // Well-formed UTF-8 in a comment stays allowed: 2, 3 and 4 bytes.
  CHECK(error_of(replace(comment, "[monitor]  # ", "[monitor]  # \xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80")) == "no error");
}

TEST_CASE("what toml++ 3 assumes away is refused first: found by libFuzzer") {
  // Where toml++ would test a character above ASCII as whitespace (an unreachable point in its
  // release build): after a value that is not followed by a line end (U+FDFF, U+00E9).
  const std::string after_value = error_of(replace(kPlant, "[monitor]", "[monitor]\nx =0\"co\xEF\xB7\xBFy"));
  CHECK(after_value.find("dir/plant.toml:22: ") == 0);
  CHECK(after_value.find("shown as '~'") != std::string::npos);
  CHECK(error_of(replace(kPlant, "[monitor]", "[monitor]\nx\xC3\xA9 = 1")).find("shown as '~'") != std::string::npos);
  // Above ASCII inside a string and a comment is fine (U+00B0, U+00B5).
  CHECK(error_of(replace(kPlant, "[monitor]", "[monitor] # \xC2\xB0" "C and \xC2\xB5m")) == "no error");
  CHECK(error_of(replace(kPlant, "name = \"test\"", "name = \"F\xC3\xB6rderschnecke 3\"")) == "no error");
  CHECK(error_of("\xEF\xBB\xBF" + kPlant) == "no error");  // a byte order mark, as some editors write
  CHECK(error_of(replace(kPlant, "[monitor]", "[monitor]\n\xEF\xBB\xBFx = 1")).find("shown as '~'") != std::string::npos);
  // A bracket closed by the other kind, and a carriage return alone.
  CHECK(error_of(replace(kPlant, "[monitor]", "[monitor]\nx = { a = [1, }")).find("dir/plant.toml:22: '}' closes a '['") == 0);
  CHECK(error_of(replace(kPlant, "[monitor]", "[monitor]\r-")).find("dir/plant.toml:21: a carriage return") == 0);
}
