// Frame helpers (frame.hpp): CAN FD lengths, the duplicate and backward-time marks, and error
// frames (linux/can/error.h classes, locations, counters) decoded into words.
#include "auger/logger/can/frame.hpp"

#include <linux/can.h>
#include <linux/can/error.h>

#include <cstdio>
#include <cstring>

namespace auger::logger {

std::uint8_t fd_dlc_to_len(std::uint8_t dlc) {
  static constexpr std::uint8_t kLen[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  return kLen[dlc & 0x0F];
}

std::uint8_t FrameOrder::mark(CanFrame* f) {
  f->marks = 0;
  if (have_last_) {
    if (f->ts_s < last_.ts_s) {
      f->marks = kMarkBackward;
    } else if (f->ts_s == last_.ts_s && f->id == last_.id && f->flags == last_.flags && f->len == last_.len &&
               f->channel == last_.channel &&
               std::memcmp(f->data, last_.data, f->remote() ? 0 : f->len) == 0) {
      f->marks = kMarkDuplicate;
    }
  }
  last_.ts_s = f->ts_s;
  last_.id = f->id;
  last_.flags = f->flags;
  last_.len = f->len;
  last_.channel = f->channel;
  if (!f->remote()) std::memcpy(last_.data, f->data, f->len);
  have_last_ = true;
  return f->marks;
}

bool is_valid_fd_len(std::size_t len) {
  return len <= 8 || len == 12 || len == 16 || len == 20 || len == 24 || len == 32 || len == 48 ||
         len == 64;
}

namespace {

void append(std::string* text, const std::string& part) {
  if (!text->empty()) *text += "; ";
  *text += part;
}

const char* protocol_location(std::uint8_t loc) {
  switch (loc) {
    case CAN_ERR_PROT_LOC_SOF: return "start of frame";
    case CAN_ERR_PROT_LOC_ID28_21: return "id bits 28-21";
    case CAN_ERR_PROT_LOC_ID20_18: return "id bits 20-18";
    case CAN_ERR_PROT_LOC_SRTR: return "substitute RTR";
    case CAN_ERR_PROT_LOC_IDE: return "identifier extension";
    case CAN_ERR_PROT_LOC_ID17_13: return "id bits 17-13";
    case CAN_ERR_PROT_LOC_ID12_05: return "id bits 12-5";
    case CAN_ERR_PROT_LOC_ID04_00: return "id bits 4-0";
    case CAN_ERR_PROT_LOC_RTR: return "RTR";
    case CAN_ERR_PROT_LOC_RES1: return "reserved bit 1";
    case CAN_ERR_PROT_LOC_RES0: return "reserved bit 0";
    case CAN_ERR_PROT_LOC_DLC: return "data length code";
    case CAN_ERR_PROT_LOC_DATA: return "data section";
    case CAN_ERR_PROT_LOC_CRC_SEQ: return "CRC sequence";
    case CAN_ERR_PROT_LOC_CRC_DEL: return "CRC delimiter";
    case CAN_ERR_PROT_LOC_ACK: return "ACK slot";
    case CAN_ERR_PROT_LOC_ACK_DEL: return "ACK delimiter";
    case CAN_ERR_PROT_LOC_EOF: return "end of frame";
    case CAN_ERR_PROT_LOC_INTERM: return "intermission";
    default: return "unspecified location";
  }
}

}  // namespace

ErrorFrameInfo decode_error_frame(const CanFrame& frame) {
  ErrorFrameInfo info;
  if (!frame.error()) return info;
  const std::uint32_t c = frame.id & CAN_ERR_MASK;
  const std::uint8_t* d = frame.data;
  const std::size_t n = frame.len;
  auto byte = [&](std::size_t i) -> std::uint8_t { return i < n ? d[i] : 0; };
  info.classes = c;
  std::string& t = info.text;
  if (c & CAN_ERR_TX_TIMEOUT) append(&t, "tx timeout");
  if (c & CAN_ERR_LOSTARB) {
    append(&t, byte(0) ? "lost arbitration at bit " + std::to_string(byte(0)) : "lost arbitration");
  }
  if (c & CAN_ERR_CRTL) {
    const std::uint8_t b = byte(1);
    if (b == CAN_ERR_CRTL_UNSPEC) append(&t, "controller problem");
    if (b & CAN_ERR_CRTL_RX_OVERFLOW) append(&t, "controller: rx buffer overflow");
    if (b & CAN_ERR_CRTL_TX_OVERFLOW) append(&t, "controller: tx buffer overflow");
    if (b & CAN_ERR_CRTL_RX_WARNING) append(&t, "controller: rx error-warning");
    if (b & CAN_ERR_CRTL_TX_WARNING) append(&t, "controller: tx error-warning");
    if (b & CAN_ERR_CRTL_RX_PASSIVE) append(&t, "controller: rx error-passive");
    if (b & CAN_ERR_CRTL_TX_PASSIVE) append(&t, "controller: tx error-passive");
    if (b & CAN_ERR_CRTL_ACTIVE) append(&t, "controller: back to error-active");
    info.error_warning = (b & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0;
    info.error_passive = (b & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0;
    info.back_to_active = (b & CAN_ERR_CRTL_ACTIVE) != 0;
  }
  if (c & CAN_ERR_PROT) {
    const std::uint8_t b = byte(2);
    std::string what;
    if (b == CAN_ERR_PROT_UNSPEC) what = "protocol violation";
    if (b & CAN_ERR_PROT_BIT) what += (what.empty() ? "" : ", ") + std::string("bit error");
    if (b & CAN_ERR_PROT_FORM) what += (what.empty() ? "" : ", ") + std::string("form error");
    if (b & CAN_ERR_PROT_STUFF) what += (what.empty() ? "" : ", ") + std::string("bit stuffing error");
    if (b & CAN_ERR_PROT_BIT0) what += (what.empty() ? "" : ", ") + std::string("cannot send dominant bit");
    if (b & CAN_ERR_PROT_BIT1) what += (what.empty() ? "" : ", ") + std::string("cannot send recessive bit");
    if (b & CAN_ERR_PROT_OVERLOAD) what += (what.empty() ? "" : ", ") + std::string("bus overload");
    if (b & CAN_ERR_PROT_ACTIVE) what += (what.empty() ? "" : ", ") + std::string("active error announcement");
    if (b & CAN_ERR_PROT_TX) what += (what.empty() ? "" : ", ") + std::string("on transmission");
    append(&t, "protocol: " + what + " at " + protocol_location(byte(3)));
  }
  if (c & CAN_ERR_TRX) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "transceiver status 0x%02X", byte(4));
    append(&t, buf);
  }
  if (c & CAN_ERR_ACK) append(&t, "no ACK on transmission");
  if (c & CAN_ERR_BUSOFF) {
    append(&t, "bus-off");
    info.bus_off = true;
  }
  if (c & CAN_ERR_BUSERROR) append(&t, "bus error");
  if (c & CAN_ERR_RESTARTED) {
    append(&t, "controller restarted");
    info.restarted = true;
  }
  if (c & CAN_ERR_CNT) {
    append(&t, "error counters tx=" + std::to_string(byte(6)) + " rx=" + std::to_string(byte(7)));
  }
  if (t.empty()) append(&t, "error frame without known class");
  return info;
}

}  // namespace auger::logger
