#pragma once
/// Signal decoding and encoding with a DBC message: bits out of a frame's payload, raw value to
/// physical value (raw * factor + offset), multiplexed pages, value-table texts.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "auger/logger/can/dbc.hpp"
#include "auger/logger/can/frame.hpp"

namespace auger::logger {

/// Reads the raw bits of a signal from a payload of `len` bytes. False when the payload is too
/// short to hold every bit of the signal (the signal is cut off). The raw value is
/// sign-extended for signed signals (returned as the two's complement bits in 64 bits).
bool extract_raw(const DbcSignal& signal, const std::uint8_t* data, std::size_t len,
                 std::uint64_t* raw);

/// Physical value of raw bits: integer (signed or not) or IEEE float/double, times factor plus
/// offset.
double raw_to_physical(const DbcSignal& signal, std::uint64_t raw);

/// Raw bits for a physical value: (phys - offset) / factor rounded to the nearest integer and
/// clamped to what the signal's bits hold. A NaN gives 0.
std::uint64_t physical_to_raw(const DbcSignal& signal, double physical);

/// Writes the raw bits of a signal into a payload of `len` bytes; false when it does not fit.
bool insert_raw(const DbcSignal& signal, std::uint64_t raw, std::uint8_t* data, std::size_t len);

struct DecodedSignal {
  const DbcSignal* signal = nullptr;
  std::uint64_t raw = 0;
  double physical = 0.0;
  const std::string* text = nullptr;  ///< value-table text of the raw value, or nullptr
};

struct DecodeCounts {
  std::size_t decoded = 0;
  std::size_t cut_off = 0;        ///< signals left out because the frame was too short
  std::size_t inactive_page = 0;  ///< multiplexed signals of another page
};

/// Decodes every signal of `message` present in `frame` into `out` (cleared first). A
/// multiplexed signal is decoded only when the multiplexor holds its page; a signal that the
/// payload does not cover is left out. O(signals x bits).
DecodeCounts decode_frame(const DbcMessage& message, const CanFrame& frame,
                          std::vector<DecodedSignal>* out);

/// One JSON line for a decoded frame: {"ts":..,"id":..,"ext":..,"msg":"..","phys":{..}} plus
/// "text":{..} for signals whose raw value has a value-table entry. Non-finite values are null.
std::string decoded_to_json(const CanFrame& frame, const DbcMessage& message,
                            const std::vector<DecodedSignal>& signals);

/// One readable line: "1765000000.050000 101 DriveStatus MotorSpeed=30 rpm Power=0.4 kW ...".
std::string decoded_to_text(const CanFrame& frame, const DbcMessage& message,
                            const std::vector<DecodedSignal>& signals);

}  // namespace auger::logger
