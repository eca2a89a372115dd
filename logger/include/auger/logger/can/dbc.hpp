#pragma once
/// DBC files (the Vector CANdb++ text format): messages (BO_), signals (SG_) with Intel (@1) and
/// Motorola (@0) byte order, signed (-) and unsigned (+), factor and offset, minimum and maximum,
/// unit, receivers; multiplexing (M, mN); value tables (VAL_); cycle times (BA_
/// "GenMsgCycleTime"); float and double signals (SIG_VALTYPE_); extended ids (bit 31 of the
/// DBC id). Other sections (CM_, BA_DEF_, NS_, ...) are read past.
///
/// Text that is wrong is a DbcError naming the file and line. Things a decoder can live with
/// (a signal reaching past its message, a value table for a signal that does not exist) are
/// warnings with their line numbers.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

namespace auger::logger {

class DbcError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ByteOrder : std::uint8_t { kIntel, kMotorola };
enum class ValueType : std::uint8_t { kInteger, kFloat32, kFloat64 };
enum class MuxRole : std::uint8_t { kNone, kMultiplexor, kMultiplexed };

struct DbcSignal {
  std::string name;
  std::uint16_t start_bit = 0;  ///< DBC numbering: LSB for Intel, MSB for Motorola
  std::uint16_t length = 0;     ///< bits, 1..64
  ByteOrder order = ByteOrder::kIntel;
  bool is_signed = false;
  ValueType type = ValueType::kInteger;
  double factor = 1.0;
  double offset = 0.0;
  double minimum = 0.0;
  double maximum = 0.0;
  std::string unit;
  MuxRole mux = MuxRole::kNone;
  std::uint32_t mux_value = 0;  ///< page of a multiplexed signal
  bool also_multiplexor = false;  ///< "mNM": extended multiplexing, read as a multiplexed signal
  std::vector<std::string> receivers;
  std::vector<std::pair<std::int64_t, std::string>> values;  ///< VAL_, sorted by raw value
  std::size_t bytes_needed = 0;  ///< payload bytes that hold every bit of the signal
  std::size_t line = 0;

  /// Text of a raw value in the value table, or nullptr.
  const std::string* value_text(std::int64_t raw) const;
};

struct DbcMessage {
  std::uint32_t id = 0;  ///< without the extended bit
  bool extended = false;
  std::string name;
  std::uint32_t size = 0;  ///< payload bytes as declared
  std::string transmitter;
  std::vector<DbcSignal> signals;
  int multiplexor = -1;    ///< index of the M signal, or -1
  double cycle_time_s = 0.0;  ///< GenMsgCycleTime, 0 when not given
  std::size_t line = 0;

  /// Index of a signal by name, or -1.
  int find_signal(std::string_view name) const;
};

struct DbcWarning {
  std::size_t line = 0;
  std::string message;
};

class DbcDatabase {
 public:
  std::string source;  ///< file name used in messages
  std::string version;
  std::vector<std::string> nodes;
  std::vector<DbcMessage> messages;
  std::vector<DbcWarning> warnings;

  /// Message of a frame's identifier, or nullptr. O(1).
  const DbcMessage* find(std::uint32_t id, bool extended) const;
  /// Message by name, or nullptr. O(messages).
  const DbcMessage* find(std::string_view name) const;
  /// Rebuilds the id index (parse_dbc does it; call after editing `messages`).
  void index();

 private:
  std::unordered_map<std::uint32_t, std::size_t> by_id_;
};

/// Parses DBC text. `source` names the file in errors ("file:line: what"). Throws DbcError.
DbcDatabase parse_dbc(std::string_view text, const std::string& source);
/// Reads and parses a DBC file. Throws DbcError (also when the file cannot be read).
DbcDatabase load_dbc(const std::string& path);

}  // namespace auger::logger
