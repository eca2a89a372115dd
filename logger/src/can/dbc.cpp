// DBC reading (dbc.hpp): a lexer and a statement parser that, after a broken statement, goes on
// at the next keyword that starts a line; the messages indexed by id and looked up by name.
#include "auger/logger/can/dbc.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace auger::logger {

const std::string* DbcSignal::value_text(std::int64_t raw) const {
  auto it = std::lower_bound(values.begin(), values.end(), raw,
                             [](const auto& entry, std::int64_t v) { return entry.first < v; });
  if (it != values.end() && it->first == raw) return &it->second;
  return nullptr;
}

int DbcMessage::find_signal(std::string_view signal_name) const {
  for (std::size_t i = 0; i < signals.size(); ++i) {
    if (signals[i].name == signal_name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

constexpr std::uint32_t kKeyExtended = 0x80000000u;

std::uint32_t key_of(std::uint32_t id, bool extended) {
  return (id & 0x1FFFFFFFu) | (extended ? kKeyExtended : 0u);
}

enum class Tok : std::uint8_t { kEnd, kIdent, kNumber, kString, kPunct };

struct Token {
  Tok kind = Tok::kEnd;
  std::string_view text;  // identifier, number text, string contents, or the punctuation
  std::size_t line = 0;
  bool first_on_line = false;
};

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& source) : text_(text), source_(source) {
    advance();
  }

  const Token& peek() const { return current_; }
  Token take() {
    Token t = current_;
    advance();
    return t;
  }

  [[noreturn]] void fail(std::size_t line, const std::string& what) const {
    throw DbcError(source_ + ":" + std::to_string(line) + ": " + what);
  }

 private:
  void advance() {
    bool new_line = current_.kind == Tok::kEnd && pos_ == 0;
    for (;;) {
      while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                     text_[pos_] == '\r' || text_[pos_] == '\n')) {
        if (text_[pos_] == '\n') {
          ++line_;
          new_line = true;
        }
        ++pos_;
      }
      // "//" comments run to the end of the line.
      if (pos_ + 1 < text_.size() && text_[pos_] == '/' && text_[pos_ + 1] == '/') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        continue;
      }
      break;
    }
    current_ = Token{};
    current_.line = line_;
    current_.first_on_line = new_line;
    if (pos_ >= text_.size()) return;
    const char c = text_[pos_];
    const std::size_t start = pos_;
    auto is_ident = [](char ch) {
      return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
             ch == '_';
    };
    auto is_digit = [](char ch) { return ch >= '0' && ch <= '9'; };
    if (c == '"') {
      ++pos_;
      const std::size_t begin = pos_;
      while (pos_ < text_.size() && text_[pos_] != '"') {
        if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) ++pos_;
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
      }
      if (pos_ >= text_.size()) fail(current_.line, "string not closed");
      current_.kind = Tok::kString;
      current_.text = text_.substr(begin, pos_ - begin);
      ++pos_;
      return;
    }
    const bool signed_number = (c == '-' || c == '+') && pos_ + 1 < text_.size() &&
                               (is_digit(text_[pos_ + 1]) || text_[pos_ + 1] == '.');
    if (is_digit(c) || signed_number || (c == '.' && pos_ + 1 < text_.size() && is_digit(text_[pos_ + 1]))) {
      ++pos_;
      while (pos_ < text_.size()) {
        const char d = text_[pos_];
        if (is_digit(d) || d == '.') {
          ++pos_;
        } else if ((d == 'e' || d == 'E') && pos_ + 1 < text_.size()) {
          ++pos_;
          if (text_[pos_] == '-' || text_[pos_] == '+') ++pos_;
        } else if (is_ident(d)) {
          // A name that starts with digits is not a number; read it as an identifier.
          while (pos_ < text_.size() && is_ident(text_[pos_])) ++pos_;
          current_.kind = Tok::kIdent;
          current_.text = text_.substr(start, pos_ - start);
          return;
        } else {
          break;
        }
      }
      current_.kind = Tok::kNumber;
      current_.text = text_.substr(start, pos_ - start);
      return;
    }
    if (is_ident(c)) {
      while (pos_ < text_.size() && is_ident(text_[pos_])) ++pos_;
      current_.kind = Tok::kIdent;
      current_.text = text_.substr(start, pos_ - start);
      return;
    }
    ++pos_;
    current_.kind = Tok::kPunct;
    current_.text = text_.substr(start, 1);
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  Token current_;
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : lex_(text, source) {
    db_.source = source;
  }

  DbcDatabase run() {
    while (lex_.peek().kind != Tok::kEnd) statement();
    finish();
    return std::move(db_);
  }

 private:
  [[noreturn]] void fail(const Token& at, const std::string& what) const {
    lex_.fail(at.line, what);
  }
  static std::string show(const Token& t) {
    if (t.kind == Tok::kEnd) return "end of file";
    if (t.kind == Tok::kString) return "\"" + std::string(t.text) + "\"";
    return "'" + std::string(t.text) + "'";
  }

  Token expect(Tok kind, const char* what) {
    Token t = lex_.take();
    if (t.kind != kind) fail(t, std::string("expected ") + what + ", found " + show(t));
    return t;
  }
  void expect_punct(char c) {
    Token t = lex_.take();
    if (t.kind != Tok::kPunct || t.text[0] != c) {
      fail(t, std::string("expected '") + c + "', found " + show(t));
    }
  }
  bool accept_punct(char c) {
    if (lex_.peek().kind == Tok::kPunct && lex_.peek().text[0] == c) {
      lex_.take();
      return true;
    }
    return false;
  }
  double number(const char* what) {
    Token t = expect(Tok::kNumber, what);
    std::string s(t.text);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) {
      fail(t, std::string("bad number for ") + what + ": '" + s + "'");
    }
    return v;
  }
  std::uint64_t unsigned_number(const char* what) {
    Token t = expect(Tok::kNumber, what);
    std::uint64_t v = 0;
    for (char c : t.text) {
      if (c < '0' || c > '9' || v > (UINT64_MAX - 9) / 10) {
        fail(t, std::string("expected a whole number for ") + what + ", found '" +
                    std::string(t.text) + "'");
      }
      v = v * 10 + static_cast<std::uint64_t>(c - '0');
    }
    return v;
  }
  std::int64_t integer(const char* what) {
    Token t = expect(Tok::kNumber, what);
    std::string s(t.text);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (end != s.c_str() + s.size() || errno == ERANGE) {
      fail(t, std::string("expected an integer for ") + what + ", found '" + s + "'");
    }
    return v;
  }
  // Skips the rest of a statement that ends with ';'. Stops early (without consuming) at a
  // keyword that starts a line, so that a missing ';' costs one statement, not the file.
  void skip_statement() {
    for (;;) {
      const Token& t = lex_.peek();
      if (t.kind == Tok::kEnd) return;
      if (t.kind == Tok::kPunct && t.text[0] == ';') {
        lex_.take();
        return;
      }
      if (t.first_on_line && t.kind == Tok::kIdent && is_section_keyword(t.text)) return;
      lex_.take();
    }
  }
  // Skips to the next token that starts a line.
  void skip_line_rest() {
    while (lex_.peek().kind != Tok::kEnd && !lex_.peek().first_on_line) lex_.take();
  }
  static bool is_section_keyword(std::string_view s) {
    static const char* kKeys[] = {"VERSION", "NS_", "BS_", "BU_", "BO_", "SG_", "CM_", "BA_DEF_",
                                  "BA_DEF_DEF_", "BA_", "VAL_", "VAL_TABLE_", "SIG_VALTYPE_",
                                  "BO_TX_BU_", "EV_", "ENVVAR_DATA_", "SIG_GROUP_", "SGTYPE_",
                                  "SG_MUL_VAL_", "BA_DEF_REL_", "BA_REL_", "BA_DEF_DEF_REL_",
                                  "SIG_TYPE_REF_", "CAT_DEF_", "CAT_", "FILTER", "BU_SG_REL_",
                                  "BU_EV_REL_", "BU_BO_REL_"};
    for (const char* k : kKeys) {
      if (s == k) return true;
    }
    return false;
  }

  void statement() {
    Token kw = lex_.take();
    if (kw.kind != Tok::kIdent) fail(kw, "expected a DBC keyword, found " + show(kw));
    const std::string_view k = kw.text;
    if (k == "VERSION") {
      db_.version = std::string(expect(Tok::kString, "the version string").text);
    } else if (k == "NS_") {
      accept_punct(':');
      // The list of new symbols is indented below NS_; it ends at the next keyword that is not
      // one of the listed symbols.
      while (lex_.peek().kind == Tok::kIdent && !(lex_.peek().first_on_line &&
                                                  (lex_.peek().text == "BS_" || lex_.peek().text == "BU_" ||
                                                   lex_.peek().text == "BO_"))) {
        lex_.take();
      }
    } else if (k == "BS_") {
      expect_punct(':');
      skip_line_rest();
    } else if (k == "BU_") {
      expect_punct(':');
      while (lex_.peek().kind == Tok::kIdent && !lex_.peek().first_on_line) {
        db_.nodes.emplace_back(lex_.take().text);
      }
    } else if (k == "BO_") {
      message(kw);
    } else if (k == "SG_") {
      signal(kw);
    } else if (k == "VAL_") {
      value_table(kw);
    } else if (k == "BA_") {
      attribute();
    } else if (k == "SIG_VALTYPE_") {
      signal_type(kw);
    } else if (k == "SG_MUL_VAL_") {
      warn(kw.line, "extended multiplexing (SG_MUL_VAL_) is not read; mN pages are used");
      skip_statement();
    } else if (is_section_keyword(k)) {
      skip_statement();
    } else {
      warn(kw.line, "unknown keyword '" + std::string(k) + "' skipped");
      skip_statement();
    }
  }

  void warn(std::size_t line, std::string what) { db_.warnings.push_back({line, std::move(what)}); }

  void message(const Token& kw) {
    const std::uint64_t raw_id = unsigned_number("the message id");
    if (raw_id > 0xFFFFFFFFull) fail(kw, "message id " + std::to_string(raw_id) + " is above 32 bits");
    DbcMessage m;
    m.line = kw.line;
    m.extended = (raw_id & 0x80000000ull) != 0;
    m.id = static_cast<std::uint32_t>(raw_id & 0x1FFFFFFFull);
    if (!m.extended && m.id > 0x7FF) {
      fail(kw, "message id " + std::to_string(raw_id) +
                   " is above 0x7FF but has no extended bit (bit 31)");
    }
    m.name = std::string(expect(Tok::kIdent, "the message name").text);
    expect_punct(':');
    const std::uint64_t size = unsigned_number("the message size");
    if (size > 64) fail(kw, "message " + m.name + " has " + std::to_string(size) + " bytes (at most 64)");
    m.size = static_cast<std::uint32_t>(size);
    if (lex_.peek().kind == Tok::kIdent && !lex_.peek().first_on_line) {
      m.transmitter = std::string(lex_.take().text);
    }
    // VECTOR__INDEPENDENT_SIG_MSG (id 0xC0000000) holds signals that belong to no message.
    pseudo_ = (raw_id & 0x40000000ull) != 0;
    if (pseudo_) {
      current_ = -1;
      return;
    }
    const std::uint32_t key = key_of(m.id, m.extended);
    // Indexed, not searched: a DBC of many messages and signals parses in linear time.
    const auto [at, fresh] = message_of_key_.emplace(key, db_.messages.size());
    if (!fresh) {
      const DbcMessage& other = db_.messages[at->second];
      fail(kw, "message " + m.name + " has the same id as " + other.name + " (line " + std::to_string(other.line) + ")");
    }
    db_.messages.push_back(std::move(m));
    signal_of_name_.emplace_back();
    current_ = static_cast<int>(db_.messages.size()) - 1;
  }

  void signal(const Token& kw) {
    if (current_ < 0 && !pseudo_) fail(kw, "SG_ before any BO_ message");
    DbcSignal s;
    s.line = kw.line;
    s.name = std::string(expect(Tok::kIdent, "the signal name").text);
    if (lex_.peek().kind == Tok::kIdent) {
      Token mux = lex_.take();
      const std::string_view t = mux.text;
      if (t == "M") {
        s.mux = MuxRole::kMultiplexor;
      } else if (t.size() >= 2 && t[0] == 'm') {
        std::size_t i = 1;
        std::uint64_t v = 0;
        while (i < t.size() && t[i] >= '0' && t[i] <= '9' && v < 0xFFFFFFFFull) {
          v = v * 10 + static_cast<std::uint64_t>(t[i] - '0');
          ++i;
        }
        if (i == 1 || v > 0xFFFFFFFFull || (i < t.size() && !(i + 1 == t.size() && t[i] == 'M'))) {
          fail(mux, "bad multiplexer indicator '" + std::string(t) + "' (M, mN or mNM)");
        }
        s.mux = MuxRole::kMultiplexed;
        s.mux_value = static_cast<std::uint32_t>(v);
        s.also_multiplexor = i < t.size();
      } else {
        fail(mux, "bad multiplexer indicator '" + std::string(t) + "' (M, mN or mNM)");
      }
    }
    expect_punct(':');
    const std::uint64_t start = unsigned_number("the start bit");
    expect_punct('|');
    const std::uint64_t length = unsigned_number("the signal length");
    expect_punct('@');
    const std::uint64_t order = unsigned_number("the byte order (0 Motorola, 1 Intel)");
    Token sign = lex_.take();
    if (sign.kind != Tok::kPunct || (sign.text[0] != '+' && sign.text[0] != '-')) {
      fail(sign, "expected '+' (unsigned) or '-' (signed) after the byte order, found " + show(sign));
    }
    if (order > 1) fail(kw, "byte order of " + s.name + " must be 0 (Motorola) or 1 (Intel)");
    if (length == 0 || length > 64) {
      fail(kw, "signal " + s.name + " has length " + std::to_string(length) + " (1..64 bits)");
    }
    if (start > 511) fail(kw, "signal " + s.name + " starts at bit " + std::to_string(start) + " (at most 511)");
    s.start_bit = static_cast<std::uint16_t>(start);
    s.length = static_cast<std::uint16_t>(length);
    s.order = order == 1 ? ByteOrder::kIntel : ByteOrder::kMotorola;
    s.is_signed = sign.text[0] == '-';
    expect_punct('(');
    s.factor = number("the factor");
    expect_punct(',');
    s.offset = number("the offset");
    expect_punct(')');
    expect_punct('[');
    s.minimum = number("the minimum");
    expect_punct('|');
    s.maximum = number("the maximum");
    expect_punct(']');
    s.unit = std::string(expect(Tok::kString, "the unit string").text);
    while (lex_.peek().kind == Tok::kIdent && !lex_.peek().first_on_line) {
      s.receivers.emplace_back(lex_.take().text);
      accept_punct(',');
    }
    if (s.factor == 0.0) fail(kw, "signal " + s.name + " has factor 0");
    // Bits the signal covers: the highest byte it touches.
    std::size_t max_bit = 0;
    if (s.order == ByteOrder::kIntel) {
      max_bit = s.start_bit + s.length - 1u;
    } else {
      std::size_t pos = s.start_bit;
      max_bit = pos;
      for (std::size_t i = 1; i < s.length; ++i) {
        pos = (pos % 8 == 0) ? pos + 15 : pos - 1;
        max_bit = std::max(max_bit, pos);
      }
    }
    s.bytes_needed = max_bit / 8 + 1;
    if (pseudo_) return;
    DbcMessage& m = db_.messages[static_cast<std::size_t>(current_)];
    if (s.bytes_needed > m.size) {
      warn(kw.line, "signal " + s.name + " reaches byte " + std::to_string(s.bytes_needed) +
                        " but message " + m.name + " has " + std::to_string(m.size) + " bytes");
    }
    auto& names = signal_of_name_[static_cast<std::size_t>(current_)];
    if (!names.emplace(s.name, m.signals.size()).second) fail(kw, "signal " + s.name + " appears twice in " + m.name);
    if (s.mux == MuxRole::kMultiplexor) {
      if (m.multiplexor >= 0) fail(kw, "message " + m.name + " has two multiplexor signals (M)");
      m.multiplexor = static_cast<int>(m.signals.size());
    }
    m.signals.push_back(std::move(s));
  }

  DbcSignal* find_signal(const Token& at, std::uint64_t raw_id, std::string_view name,
                         const char* section) {
    const bool ext = (raw_id & 0x80000000ull) != 0;
    const std::uint32_t key = key_of(static_cast<std::uint32_t>(raw_id & 0x1FFFFFFFull), ext);
    if (const auto it = message_of_key_.find(key); it != message_of_key_.end()) {
      DbcMessage& m = db_.messages[it->second];
      const auto& names = signal_of_name_[it->second];
      if (const auto si = names.find(std::string(name)); si != names.end()) return &m.signals[si->second];
      warn(at.line, std::string(section) + " for signal " + std::string(name) +
                        " that message " + m.name + " does not have");
      return nullptr;
    }
    if ((raw_id & 0x40000000ull) == 0) {
      warn(at.line, std::string(section) + " for message id " + std::to_string(raw_id) +
                        " that the file does not define");
    }
    return nullptr;
  }

  void value_table(const Token& kw) {
    if (lex_.peek().kind != Tok::kNumber) {  // VAL_ for an environment variable
      skip_statement();
      return;
    }
    const std::uint64_t raw_id = unsigned_number("the message id");
    Token name = expect(Tok::kIdent, "the signal name");
    std::vector<std::pair<std::int64_t, std::string>> values;
    for (;;) {
      if (accept_punct(';')) break;
      if (lex_.peek().kind != Tok::kNumber) {
        fail(lex_.peek(), "expected a raw value or ';' in VAL_, found " + show(lex_.peek()));
      }
      const std::int64_t v = integer("a raw value");
      values.emplace_back(v, std::string(expect(Tok::kString, "the value description").text));
    }
    std::sort(values.begin(), values.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    if (DbcSignal* s = find_signal(kw, raw_id, name.text, "VAL_")) s->values = std::move(values);
  }

  void signal_type(const Token& kw) {
    const std::uint64_t raw_id = unsigned_number("the message id");
    Token name = expect(Tok::kIdent, "the signal name");
    accept_punct(':');
    const std::uint64_t type = unsigned_number("the value type (0, 1 float, 2 double)");
    expect_punct(';');
    DbcSignal* s = find_signal(kw, raw_id, name.text, "SIG_VALTYPE_");
    if (s == nullptr) return;
    if (type == 1) {
      if (s->length != 32) fail(kw, "float signal " + s->name + " must be 32 bits long");
      s->type = ValueType::kFloat32;
    } else if (type == 2) {
      if (s->length != 64) fail(kw, "double signal " + s->name + " must be 64 bits long");
      s->type = ValueType::kFloat64;
    } else if (type != 0) {
      fail(kw, "value type of " + s->name + " must be 0, 1 or 2");
    }
  }

  void attribute() {
    Token name = expect(Tok::kString, "the attribute name");
    if (name.text != "GenMsgCycleTime" || !(lex_.peek().kind == Tok::kIdent && lex_.peek().text == "BO_")) {
      skip_statement();
      return;
    }
    lex_.take();
    const std::uint64_t raw_id = unsigned_number("the message id");
    const double ms = number("the cycle time in ms");
    expect_punct(';');
    const bool ext = (raw_id & 0x80000000ull) != 0;
    const std::uint32_t key = key_of(static_cast<std::uint32_t>(raw_id & 0x1FFFFFFFull), ext);
    if (const auto it = message_of_key_.find(key); it != message_of_key_.end()) {
      DbcMessage& m = db_.messages[it->second];
      if (ms < 0) fail(name, "negative cycle time for " + m.name);
      m.cycle_time_s = ms * 1e-3;
      return;
    }
    warn(name.line, "GenMsgCycleTime for message id " + std::to_string(raw_id) +
                        " that the file does not define");
  }

  void finish() {
    for (DbcMessage& m : db_.messages) {
      for (DbcSignal& s : m.signals) {
        if (s.mux == MuxRole::kMultiplexed && m.multiplexor < 0) {
          lex_.fail(s.line, "signal " + s.name + " is multiplexed (m" +
                                std::to_string(s.mux_value) + ") but message " + m.name +
                                " has no multiplexor signal (M)");
        }
      }
    }
    db_.index();
  }

  Lexer lex_;
  DbcDatabase db_;
  std::unordered_map<std::uint32_t, std::size_t> message_of_key_;                  // key_of -> message
  std::vector<std::unordered_map<std::string, std::size_t>> signal_of_name_;       // per message
  int current_ = -1;
  bool pseudo_ = false;
};

}  // namespace

const DbcMessage* DbcDatabase::find(std::uint32_t id, bool extended) const {
  auto it = by_id_.find(key_of(id, extended));
  return it == by_id_.end() ? nullptr : &messages[it->second];
}

const DbcMessage* DbcDatabase::find(std::string_view name) const {
  for (const DbcMessage& m : messages) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

void DbcDatabase::index() {
  by_id_.clear();
  for (std::size_t i = 0; i < messages.size(); ++i) {
    by_id_[key_of(messages[i].id, messages[i].extended)] = i;
  }
}

DbcDatabase parse_dbc(std::string_view text, const std::string& source) {
  // A UTF-8 byte order mark (editors on Windows write one) is not part of the first keyword.
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.remove_prefix(3);
  return Parser(text, source).run();
}

DbcDatabase load_dbc(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw DbcError(path + ": is a folder, not a DBC file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DbcError(path + ": cannot open DBC file: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw DbcError(path + ": read error");
  return parse_dbc(text.str(), path);
}

}  // namespace auger::logger
