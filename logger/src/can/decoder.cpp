// Signal bits in and out of a payload (decoder.hpp): Intel and Motorola bit walks, raw to
// physical and back, a frame's signals by multiplexer page, and a decoded frame as JSON or text.
#include "auger/logger/can/decoder.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include <nlohmann/json.hpp>

namespace auger::logger {

namespace {

// Next bit position of a Motorola signal, walking from its MSB towards its LSB in the DBC's
// sawtooth numbering: inside a byte bit k is followed by bit k-1, and bit 0 of byte j by bit 7
// of byte j+1 (position + 15).
inline std::size_t motorola_next(std::size_t pos) { return (pos % 8 == 0) ? pos + 15 : pos - 1; }

inline bool get_bit(const std::uint8_t* data, std::size_t pos) {
  return ((data[pos / 8] >> (pos % 8)) & 1u) != 0;
}

inline void set_bit(std::uint8_t* data, std::size_t pos, bool value) {
  const auto mask = static_cast<std::uint8_t>(1u << (pos % 8));
  if (value) {
    data[pos / 8] = static_cast<std::uint8_t>(data[pos / 8] | mask);
  } else {
    data[pos / 8] = static_cast<std::uint8_t>(data[pos / 8] & ~mask);
  }
}

}  // namespace

bool extract_raw(const DbcSignal& signal, const std::uint8_t* data, std::size_t len,
                 std::uint64_t* raw) {
  if (signal.bytes_needed > len || signal.length == 0 || signal.length > 64) return false;
  std::uint64_t v = 0;
  const std::size_t n = signal.length;
  if (signal.order == ByteOrder::kIntel) {
    std::size_t pos = signal.start_bit;
    std::size_t i = 0;
    // Whole bytes when aligned, single bits at the edges.
    while (i < n) {
      if (pos % 8 == 0 && n - i >= 8) {
        v |= static_cast<std::uint64_t>(data[pos / 8]) << i;
        i += 8;
        pos += 8;
      } else {
        v |= static_cast<std::uint64_t>(get_bit(data, pos)) << i;
        ++i;
        ++pos;
      }
    }
  } else {
    std::size_t pos = signal.start_bit;
    for (std::size_t i = 0; i < n; ++i) {
      v = (v << 1) | static_cast<std::uint64_t>(get_bit(data, pos));
      if (i + 1 < n) pos = motorola_next(pos);
    }
  }
  if (signal.is_signed && signal.type == ValueType::kInteger && n < 64 && ((v >> (n - 1)) & 1u)) {
    v |= ~((std::uint64_t{1} << n) - 1);
  }
  *raw = v;
  return true;
}

double raw_to_physical(const DbcSignal& signal, std::uint64_t raw) {
  double value = 0.0;
  switch (signal.type) {
    case ValueType::kFloat32: {
      const auto bits = static_cast<std::uint32_t>(raw);
      float f = 0.0f;
      std::memcpy(&f, &bits, sizeof f);
      value = static_cast<double>(f);
      break;
    }
    case ValueType::kFloat64:
      std::memcpy(&value, &raw, sizeof value);
      break;
    case ValueType::kInteger:
      value = signal.is_signed ? static_cast<double>(static_cast<std::int64_t>(raw))
                               : static_cast<double>(raw);
      break;
  }
  return value * signal.factor + signal.offset;
}

std::uint64_t physical_to_raw(const DbcSignal& signal, double physical) {
  if (std::isnan(physical)) return 0;
  const double scaled = (physical - signal.offset) / signal.factor;
  if (signal.type == ValueType::kFloat32) {
    const auto f = static_cast<float>(scaled);
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    return bits;
  }
  if (signal.type == ValueType::kFloat64) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &scaled, sizeof bits);
    return bits;
  }
  const double r = std::round(scaled);
  const unsigned n = signal.length;
  if (signal.is_signed) {
    const double lo = -std::ldexp(1.0, static_cast<int>(n) - 1);
    const double hi = std::ldexp(1.0, static_cast<int>(n) - 1) - 1.0;
    const double c = r < lo ? lo : (r > hi ? hi : r);
    const auto v = static_cast<std::int64_t>(c);
    const std::uint64_t mask = n >= 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << n) - 1);
    return static_cast<std::uint64_t>(v) & mask;
  }
  const double hi = n >= 64 ? 18446744073709549568.0 : std::ldexp(1.0, static_cast<int>(n)) - 1.0;
  const double c = r < 0 ? 0 : (r > hi ? hi : r);
  return static_cast<std::uint64_t>(c);
}

bool insert_raw(const DbcSignal& signal, std::uint64_t raw, std::uint8_t* data, std::size_t len) {
  if (signal.bytes_needed > len || signal.length == 0 || signal.length > 64) return false;
  const std::size_t n = signal.length;
  if (signal.order == ByteOrder::kIntel) {
    for (std::size_t i = 0; i < n; ++i) set_bit(data, signal.start_bit + i, ((raw >> i) & 1u) != 0);
  } else {
    std::size_t pos = signal.start_bit;
    for (std::size_t i = 0; i < n; ++i) {
      set_bit(data, pos, ((raw >> (n - 1 - i)) & 1u) != 0);
      if (i + 1 < n) pos = motorola_next(pos);
    }
  }
  return true;
}

DecodeCounts decode_frame(const DbcMessage& message, const CanFrame& frame,
                          std::vector<DecodedSignal>* out) {
  out->clear();
  DecodeCounts counts;
  if (frame.remote() || frame.error()) return counts;
  bool have_page = false;
  std::uint64_t page = 0;
  if (message.multiplexor >= 0) {
    const DbcSignal& mux = message.signals[static_cast<std::size_t>(message.multiplexor)];
    have_page = extract_raw(mux, frame.data, frame.len, &page);
  }
  for (const DbcSignal& s : message.signals) {
    if (s.mux == MuxRole::kMultiplexed && (!have_page || page != s.mux_value)) {
      ++counts.inactive_page;
      continue;
    }
    DecodedSignal d;
    if (!extract_raw(s, frame.data, frame.len, &d.raw)) {
      ++counts.cut_off;
      continue;
    }
    d.signal = &s;
    d.physical = raw_to_physical(s, d.raw);
    if (!s.values.empty() && s.type == ValueType::kInteger) {
      d.text = s.value_text(static_cast<std::int64_t>(d.raw));
    }
    out->push_back(d);
    ++counts.decoded;
  }
  return counts;
}

std::string decoded_to_json(const CanFrame& frame, const DbcMessage& message,
                            const std::vector<DecodedSignal>& signals) {
  nlohmann::ordered_json j;
  j["ts"] = frame.ts_s;
  j["id"] = frame.id;
  j["ext"] = frame.extended();
  j["msg"] = message.name;
  nlohmann::ordered_json phys = nlohmann::ordered_json::object();
  nlohmann::ordered_json text = nlohmann::ordered_json::object();
  for (const DecodedSignal& d : signals) {
    if (std::isfinite(d.physical)) {
      phys[d.signal->name] = d.physical;
    } else {
      phys[d.signal->name] = nullptr;
    }
    if (d.text != nullptr) text[d.signal->name] = *d.text;
  }
  j["phys"] = std::move(phys);
  if (!text.empty()) j["text"] = std::move(text);
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string decoded_to_text(const CanFrame& frame, const DbcMessage& message,
                            const std::vector<DecodedSignal>& signals) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.6f %0*X%s %s", frame.ts_s, frame.extended() ? 8 : 3, frame.id,
                frame.extended() ? "x" : "", message.name.c_str());
  std::string line = buf;
  for (const DecodedSignal& d : signals) {
    std::snprintf(buf, sizeof buf, " %s=%.10g", d.signal->name.c_str(), d.physical);
    line += buf;
    if (!d.signal->unit.empty()) line += " " + d.signal->unit;
    if (d.text != nullptr) line += " (" + *d.text + ")";
  }
  return line;
}

}  // namespace auger::logger
