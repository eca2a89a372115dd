// DBC parsing: messages, signals, byte orders, multiplexing, value tables, cycle times,
// extended ids; errors with line numbers; warnings for what a decoder can live with.
#include <doctest/doctest.h>

#include <algorithm>
#include <ctime>
#include <string>

#include "auger/logger/can/dbc.hpp"

using namespace auger::logger;

namespace {

const char* kDbc = R"(VERSION "test 1"

NS_ :
    NS_DESC_
    CM_
    BA_DEF_
    BA_
    VAL_
    SIG_VALTYPE_

BS_:

BU_: Drive Scale Ctrl

BO_ 257 DriveStatus: 8 Drive
 SG_ Speed : 0|16@1+ (0.1,0) [0|6553.5] "rpm" Ctrl
 SG_ Torque : 16|16@1- (0.01,-5) [-332.68|322.67] "Nm" Ctrl,Scale
 SG_ State : 32|8@1+ (1,0) [0|3] "" Ctrl

BO_ 2566869008 ScaleStatus: 8 Scale
 SG_ Flow : 7|16@0+ (0.001,0) [0|65.535] "t/h" Ctrl

BO_ 769 Hopper: 8 Scale
 SG_ Page M : 0|8@1+ (1,0) [0|1] "" Ctrl
 SG_ Level m0 : 8|16@1+ (0.1,0) [0|100] "%" Ctrl
 SG_ Hours m1 : 8|32@1+ (0.01,0) [0|1e7] "h" Ctrl

BO_ 770 Floaty: 8 Scale
 SG_ Value : 0|32@1- (1,0) [0|0] "" Ctrl

BO_ 3221225472 VECTOR__INDEPENDENT_SIG_MSG: 0 Vector__XXX
 SG_ Orphan : 0|8@1+ (1,0) [0|0] "" Vector__XXX

CM_ SG_ 257 Speed "Motor speed;
with a ; in a two-line comment";
BA_DEF_ BO_ "GenMsgCycleTime" INT 0 10000;
BA_DEF_DEF_ "GenMsgCycleTime" 0;
BA_ "GenMsgCycleTime" BO_ 257 20;
BA_ "GenMsgCycleTime" BO_ 2566869008 100;
BA_ "SomethingElse" BO_ 257 1;
VAL_ 257 State 0 "off" 1 "running" 2 "fault" ;
SIG_VALTYPE_ 770 Value : 1;
)";

std::string error_of(const std::string& text) {
  try {
    parse_dbc(text, "bad.dbc");
  } catch (const DbcError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHead = "VERSION \"\"\n\nBS_:\n\nBU_: A\n";  // 5 lines

}  // namespace

TEST_CASE("a DBC with every supported section") {
  const DbcDatabase db = parse_dbc(kDbc, "test.dbc");
  CHECK(db.version == "test 1");
  CHECK(db.nodes.size() == 3);
  REQUIRE(db.messages.size() == 4);  // the independent-signal pseudo message is not one
  CHECK(db.warnings.empty());

  const DbcMessage* drive = db.find(257, false);
  REQUIRE(drive != nullptr);
  CHECK(drive->name == "DriveStatus");
  CHECK(drive->size == 8);
  CHECK(drive->transmitter == "Drive");
  CHECK(drive->cycle_time_s == doctest::Approx(0.020));
  REQUIRE(drive->signals.size() == 3);
  const DbcSignal& torque = drive->signals[1];
  CHECK(torque.is_signed);
  CHECK(torque.order == ByteOrder::kIntel);
  CHECK(torque.factor == 0.01);
  CHECK(torque.offset == -5.0);
  CHECK(torque.minimum == -332.68);
  CHECK(torque.unit == "Nm");
  CHECK(torque.receivers.size() == 2);
  const DbcSignal& state = drive->signals[2];
  REQUIRE(state.values.size() == 3);
  REQUIRE(state.value_text(2) != nullptr);
  CHECK(*state.value_text(2) == "fault");
  CHECK(state.value_text(7) == nullptr);

  // Bit 31 of the DBC id marks a 29-bit id.
  const DbcMessage* scale = db.find(0x18FF5010, true);
  REQUIRE(scale != nullptr);
  CHECK(db.find(0x18FF5010, false) == nullptr);
  CHECK(scale->extended);
  CHECK(scale->signals[0].order == ByteOrder::kMotorola);
  CHECK(scale->signals[0].bytes_needed == 2);
  CHECK(scale->cycle_time_s == doctest::Approx(0.1));

  const DbcMessage* hopper = db.find("Hopper");
  REQUIRE(hopper != nullptr);
  CHECK(hopper->multiplexor == 0);
  CHECK(hopper->signals[1].mux == MuxRole::kMultiplexed);
  CHECK(hopper->signals[1].mux_value == 0);
  CHECK(hopper->signals[2].mux_value == 1);
  CHECK(hopper->cycle_time_s == 0.0);

  CHECK(db.find(770, false)->signals[0].type == ValueType::kFloat32);
}

TEST_CASE("wrong DBC text is an error naming file and line") {
  CHECK(error_of(kHead + " SG_ X : 0|8@1+ (1,0) [0|1] \"\" A\n").find("bad.dbc:6:") == 0);
  CHECK(error_of(kHead + "BO_ 100 M: 8 A\n SG_ X : 0|8@1+ (1,0) [0|1 \"\" A\n").find("bad.dbc:7: expected ']'") == 0);
  CHECK(error_of(kHead + "BO_ 100 M: 8 A\n SG_ X : 0|0@1+ (1,0) [0|1] \"\" A\n").find("bad.dbc:7:") == 0);
  CHECK(error_of(kHead + "BO_ 100 M: 8 A\n SG_ X : 0|8@2+ (1,0) [0|1] \"\" A\n").find("bad.dbc:7:") == 0);
  CHECK(error_of(kHead + "BO_ 100 M: 8 A\n SG_ X : 0|8@1* (1,0) [0|1] \"\" A\n").find("bad.dbc:7:") == 0);
  CHECK(error_of(kHead + "BO_ 100 M: 8 A\n\nBO_ 100 N: 8 A\n").find("bad.dbc:8: message N has the same id") == 0);
  CHECK(error_of(kHead + "BO_ 4000 M: 8 A\n").find("bad.dbc:6:") == 0);   // 11-bit id above 0x7FF
  CHECK(error_of(kHead + "BO_ 100 M: 65 A\n").find("bad.dbc:6:") == 0);
  CHECK(error_of(kHead + "BO_ 100 M: 8 A\n SG_ X m1 : 0|8@1+ (1,0) [0|1] \"\" A\n")
            .find("bad.dbc:7: signal X is multiplexed") == 0);
  CHECK(error_of(kHead + "CM_ \"open string\n\n").find("bad.dbc:6: string not closed") == 0);
  CHECK(error_of(kHead + "BO_ 100 M: 8 A\n SG_ X : 0|8@1+ (1,0) [0|1] \"\" A\n SG_ X : 8|8@1+ (1,0) [0|1] \"\" A\n")
            .find("bad.dbc:8: signal X appears twice") == 0);
}

TEST_CASE("things a decoder can live with are warnings with line numbers") {
  const DbcDatabase db = parse_dbc(kHead + "BO_ 100 M: 2 A\n SG_ X : 8|16@1+ (1,0) [0|1] \"\" A\n"
                                           "VAL_ 100 Nope 0 \"zero\" ;\nVAL_ 999 X 0 \"zero\" ;\n"
                                           "WEIRD_ thing ;\n",
                                   "w.dbc");
  REQUIRE(db.warnings.size() == 4);
  CHECK(db.warnings[0].line == 7);
  CHECK(db.warnings[0].message.find("reaches byte 3") != std::string::npos);
  CHECK(db.warnings[1].line == 8);
  CHECK(db.warnings[2].line == 9);
  CHECK(db.warnings[3].line == 10);
}

TEST_CASE("missing DBC file") {
  CHECK_THROWS_WITH_AS(load_dbc("/nonexistent/x.dbc"), doctest::Contains("x.dbc"), DbcError);
}

TEST_CASE("a UTF-8 byte order mark is accepted; a folder is not a DBC") {
  const DbcDatabase db = parse_dbc("\xEF\xBB\xBF" "BO_ 256 Drive: 8 A\n SG_ Speed : 0|16@1+ (0.1,0) [0|6553.5] \"rpm\" B\n", "bom.dbc");
  REQUIRE(db.messages.size() == 1);
  CHECK(db.messages[0].name == "Drive");
  CHECK_THROWS_WITH_AS(load_dbc(AUGER_BINARY_DIR), doctest::Contains("is a folder"), DbcError);
}

TEST_CASE("a DBC of 200000 signals parses in linear time") {
  // Messages (29-bit ids) of one signal each, and comments that look signals up; the time for
  // 4x the signals must grow about 4x (quadratic: 16x), whatever the machine's load.
  auto make = [](int messages) {
    std::string text;
    text.reserve(static_cast<std::size_t>(messages) * 80);
    for (int m = 0; m < messages; ++m) {
      const std::string id = std::to_string(0x80000000u + static_cast<unsigned>(m));
      text += "BO_ " + id + " M" + std::to_string(m) + ": 8 A\n SG_ S : 0|8@1+ (1,0) [0|255] \"\" B\n";
    }
    for (int m = 0; m < messages; m += 7)
      text += "CM_ SG_ " + std::to_string(0x80000000u + static_cast<unsigned>(m)) + " S \"c\";\n";
    return text;
  };
  // The process's CPU time, not the wall clock (other processes on a shared machine do not count),
  // and the least of three parses (a cache disturbed once slows one parse, not all three).
  auto seconds = [](const std::string& text, std::size_t expect) {
    double best = 1e300;
    for (int k = 0; k < 3; ++k) {
      const std::clock_t c0 = std::clock();
      const DbcDatabase db = parse_dbc(text, "big.dbc");
      best = std::min(best, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
      CHECK(db.messages.size() == expect);
    }
    return best;
  };
  const std::string small = make(50000), big = make(200000);
  const double t_small = seconds(small, 50000), t_big = seconds(big, 200000);
  MESSAGE("50000 signals in " << t_small << " s, 200000 in " << t_big << " s");
  CHECK(t_big < 8.0 * t_small + 0.5);
  CHECK(t_big < 60.0);
}
