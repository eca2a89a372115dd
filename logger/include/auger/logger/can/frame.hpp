#pragma once
/// One CAN or CAN FD frame as the logger carries it from any source (SocketCAN, candump log,
/// python-can database) to the decoder and the store. Plain data, no heap.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace auger::logger {

/// Bits of CanFrame::flags.
enum FrameFlag : std::uint8_t {
  kFrameExtended = 0x01,  ///< 29-bit identifier
  kFrameRemote = 0x02,    ///< remote transmission request: no payload, `len` is the asked DLC
  kFrameError = 0x04,     ///< error frame: `id` holds the error classes (CAN_ERR_*), data details
  kFrameFd = 0x08,        ///< CAN FD frame
  kFrameBrs = 0x10,       ///< CAN FD bit rate switch
  kFrameEsi = 0x20,       ///< CAN FD error state indicator
};

/// Bits of CanFrame::marks: what a source noticed about a frame's place in the record.
enum FrameMark : std::uint8_t {
  kMarkDuplicate = 0x01,  ///< same time, id and payload as the frame before it
  kMarkBackward = 0x02,   ///< time stamp earlier than the frame before it
};

constexpr std::size_t kMaxFramePayload = 64;

struct CanFrame {
  double ts_s = 0.0;          ///< seconds since the Unix epoch (or since the source's origin)
  std::uint32_t id = 0;       ///< identifier without flag bits; error classes for error frames
  std::uint8_t len = 0;       ///< payload bytes 0..64 (remote: the requested length)
  std::uint8_t flags = 0;     ///< FrameFlag bits
  std::uint8_t marks = 0;     ///< FrameMark bits
  std::uint8_t channel = 0;   ///< index of the interface name in the source's channel list
  std::uint8_t data[kMaxFramePayload] = {};

  bool extended() const { return (flags & kFrameExtended) != 0; }
  bool remote() const { return (flags & kFrameRemote) != 0; }
  bool error() const { return (flags & kFrameError) != 0; }
  bool fd() const { return (flags & kFrameFd) != 0; }
};

/// Marks each frame against the one before it from the same source (kMarkBackward,
/// kMarkDuplicate), as every file reader does; file order is kept, nothing is dropped.
class FrameOrder {
 public:
  /// Sets `frame->marks` and returns them. O(payload length).
  std::uint8_t mark(CanFrame* frame);

 private:
  CanFrame last_;
  bool have_last_ = false;
};

/// Payload length of a CAN FD DLC code 0..15 (0..8, 12, 16, 20, 24, 32, 48, 64).
std::uint8_t fd_dlc_to_len(std::uint8_t dlc);
/// True for the payload lengths a CAN FD frame can have.
bool is_valid_fd_len(std::size_t len);

/// The error classes of an error frame (linux/can/error.h), decoded into words a plant
/// engineer reads: e.g. "bus-off", "controller: rx error-passive", "protocol: bit stuffing
/// error at data section", "error counters tx=130 rx=0".
struct ErrorFrameInfo {
  std::uint32_t classes = 0;   ///< CAN_ERR_* class bits
  bool bus_off = false;
  bool error_passive = false;  ///< rx or tx reached error passive
  bool error_warning = false;  ///< rx or tx reached the warning level
  bool restarted = false;
  bool back_to_active = false;
  std::string text;            ///< the classes and details, "; "-separated
};

/// Decodes an error frame. For a frame without kFrameError the result has no classes.
ErrorFrameInfo decode_error_frame(const CanFrame& frame);

/// Feeds each line of `text` (without its newline) to `parser.parse_line` and calls
/// `sink(const CanFrame&)` with every frame: the text logs' parse_buffer.
template <class Parser, class Sink>
void parse_text_lines(Parser& parser, std::string_view text, Sink&& sink) {
  std::size_t pos = 0;
  CanFrame frame;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    if (parser.parse_line(text.substr(pos, end - pos), &frame)) sink(static_cast<const CanFrame&>(frame));
    pos = end + 1;
  }
}

}  // namespace auger::logger
