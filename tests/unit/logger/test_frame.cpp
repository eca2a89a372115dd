// Error-frame classes (linux/can/error.h) and CAN FD lengths.
#include <doctest/doctest.h>
#include <linux/can.h>
#include <linux/can/error.h>

#include "auger/logger/can/frame.hpp"

using namespace auger::logger;

TEST_CASE("CAN FD DLC codes map to the standard lengths") {
  const int expected[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  for (int dlc = 0; dlc < 16; ++dlc) {
    CHECK(fd_dlc_to_len(static_cast<std::uint8_t>(dlc)) == expected[dlc]);
    CHECK(is_valid_fd_len(static_cast<std::size_t>(expected[dlc])));
  }
  CHECK_FALSE(is_valid_fd_len(9));
  CHECK_FALSE(is_valid_fd_len(63));
  CHECK_FALSE(is_valid_fd_len(65));
}

TEST_CASE("error frames decode into their classes") {
  CanFrame f;
  f.flags = kFrameError;
  f.len = 8;
  SUBCASE("bus-off") {
    f.id = CAN_ERR_BUSOFF;
    const ErrorFrameInfo i = decode_error_frame(f);
    CHECK(i.bus_off);
    CHECK(i.text.find("bus-off") != std::string::npos);
  }
  SUBCASE("controller error-passive with counters") {
    f.id = CAN_ERR_CRTL | CAN_ERR_CNT;
    f.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
    f.data[6] = 130;
    f.data[7] = 5;
    const ErrorFrameInfo i = decode_error_frame(f);
    CHECK(i.error_passive);
    CHECK_FALSE(i.bus_off);
    CHECK(i.text.find("tx error-passive") != std::string::npos);
    CHECK(i.text.find("tx=130 rx=5") != std::string::npos);
  }
  SUBCASE("protocol violation with location") {
    f.id = CAN_ERR_PROT;
    f.data[2] = CAN_ERR_PROT_STUFF;
    f.data[3] = CAN_ERR_PROT_LOC_DATA;
    const ErrorFrameInfo i = decode_error_frame(f);
    CHECK(i.text == "protocol: bit stuffing error at data section");
  }
  SUBCASE("restart and no ack") {
    f.id = CAN_ERR_RESTARTED | CAN_ERR_ACK;
    const ErrorFrameInfo i = decode_error_frame(f);
    CHECK(i.restarted);
    CHECK(i.text.find("no ACK") != std::string::npos);
  }
  SUBCASE("a data frame has no classes") {
    f.flags = 0;
    f.id = CAN_ERR_BUSOFF;
    CHECK(decode_error_frame(f).classes == 0);
  }
}
