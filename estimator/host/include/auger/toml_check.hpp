#pragma once
/// Checks shared by the TOML readers of the workstation parts (the DEM scenario files and the
/// logger's plant files): unknown keys and sections are errors that name the file, the line and
/// the key, and numbers must be finite. Header-only and workstation-only: the estimator itself
/// does not use it and does not link toml++; a target that includes it links toml++.
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <toml++/toml.h>

namespace auger::toml_check {

/// "file:line" of a node (just "file" when the node has no source position).
inline std::string where(const std::string& file, const toml::node& n) {
  std::ostringstream os;
  os << file;
  if (n.source().begin.line > 0) os << ":" << n.source().begin.line;
  return os.str();
}

/// Throws E("file:line: unknown key 'k' in <section> (known: ...)") for the first key of `table` that is not
/// in `known`. `section` is as the user reads it: "[monitor]", "the top level".
template <class E = std::runtime_error>
void unknown_keys(const toml::table& table, const std::string& file, const std::string& section,
                  const std::set<std::string>& known) {
  for (const auto& [name, node] : table) {
    const std::string k(name.str());
    if (known.count(k)) continue;
    std::string list;
    for (const std::string& s : known) list += (list.empty() ? "" : ", ") + s;
    throw E(where(file, node) + ": unknown key '" + k + "'" + (node.is_table() ? " (a section)" : "") + " in " +
            section + " (known: " + list + ")");
  }
}

/// Refuses, before toml++ parses `text`, what that parser does not refuse cleanly (toml++ 3
/// assumes it away: TOML_ASSERT_ASSUME or TOML_UNREACHABLE, an assertion in a debug build and
/// undefined behaviour in a release one; libFuzzer finds each):
/// - a NUL byte, a carriage return alone (not before a line feed), and bytes that are not UTF-8;
/// - a table header that does not start with a key character or a quote (`[,monitor]`);
/// - a bracket closed by the other kind (`[1, }`; brackets are tracked over lines outside
///   strings and comments, and a multi-line string's lines are read as if outside);
/// - a character above ASCII anywhere toml++ might test it as whitespace (its test of
///   U+00A1..U+0499 and other ranges reaches an unreachable point): outside strings and
///   comments, and after a line-ending backslash. toml++ itself says where strings are: a copy
///   with each such byte replaced by '~' (allowed in strings and comments only) is parsed first,
///   and its error, if any, is the file's.
/// Throws E("file:line: ...").
template <class E = std::runtime_error>
void refuse_unparseable(std::string_view text, const std::string& file) {
  std::size_t line = 1;
  auto fail = [&](const std::string& what) { throw E(file + ":" + std::to_string(line) + ": " + what); };
  bool any_high = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\0') fail("a NUL byte: not a TOML text file");
    if (text[i] == '\n') ++line;
    if (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) fail("a carriage return that does not end a line");
    const auto b = static_cast<unsigned char>(text[i]);
    if (b < 0x80) continue;
    any_high = true;
    const int n = b >= 0xF0 && b <= 0xF4 ? 3 : b >= 0xE0 && b < 0xF0 ? 2 : b >= 0xC2 && b < 0xE0 ? 1 : -1;
    std::uint32_t cp = n == 3 ? b & 0x07u : n == 2 ? b & 0x0Fu : b & 0x1Fu;
    bool ok = n > 0 && i + static_cast<std::size_t>(n) < text.size();
    for (int k = 1; ok && k <= n; ++k) {
      const auto c = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      ok = (c & 0xC0u) == 0x80u;
      cp = (cp << 6) | (c & 0x3Fu);
    }
    // Overlong forms, UTF-16 surrogates and code points past U+10FFFF are not UTF-8 either.
    ok = ok && !(n == 2 && cp < 0x800) && !(n == 3 && (cp < 0x10000 || cp > 0x10FFFF)) && !(cp >= 0xD800 && cp <= 0xDFFF);
    if (!ok) fail("not UTF-8 (byte " + std::to_string(b) + "): a TOML file is UTF-8 text");
    // A line-ending backslash: toml++ skips the blanks and line breaks after it, testing each.
    std::size_t back = i;
    while (back > 0 && (text[back - 1] == ' ' || text[back - 1] == '\t' || text[back - 1] == '\n' || text[back - 1] == '\r')) --back;
    if (back < i && back > 0 && text[back - 1] == '\\' && text.substr(back, i - back).find('\n') != std::string_view::npos)
      fail("a character above ASCII after a line-ending backslash");
    i += static_cast<std::size_t>(n);
  }
  // Table headers are the lines that start with '[' outside a value (an array may go on over
  // several lines); brackets are tracked outside strings and comments.
  line = 1;
  std::string open;  // the arrays and inline tables open here, innermost last
  for (std::size_t pos = 0; pos <= text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::size_t i = text.find_first_not_of(" \t", pos);
    if (open.empty() && i < end && text[i] == '[') {
      ++i;
      if (i < end && text[i] == '[') ++i;
      while (i < end && (text[i] == ' ' || text[i] == '\t')) ++i;
      const char c = i < end ? text[i] : '\n';
      const bool key = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                       c == '-' || c == '"' || c == '\'' || c == ']';
      if (!key) fail("a table header must start with a key" + (c == '\n' || c == '\r' ? std::string() : ", not '" + std::string(1, c) + "'"));
    }
    char quote = 0;
    for (std::size_t k = pos; k < end; ++k) {
      const char c = text[k];
      if (quote != 0) {
        if (c == '\\' && quote == '"') ++k;
        else if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '#') {
        break;
      } else if (c == '[' || c == '{') {
        open.push_back(c);
      } else if ((c == ']' || c == '}') && !open.empty()) {
        if ((c == ']') != (open.back() == '[')) fail("'" + std::string(1, c) + "' closes a '" + std::string(1, open.back()) + "'");
        open.pop_back();
      }
    }
    pos = end + 1;
    ++line;
  }
  if (!any_high) return;
  // A byte order mark at the start is toml++'s to skip: it stays in the copy.
  const std::size_t bom = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  std::string ascii(text);
  for (std::size_t i = bom; i < ascii.size(); ++i)
    if (static_cast<unsigned char>(ascii[i]) >= 0x80) ascii[i] = '~';
  try {
    (void)toml::parse(std::string_view(ascii), std::string_view(file));
  } catch (const toml::parse_error& e) {
    throw E(file + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()) +
            " (a character above ASCII is shown as '~': TOML allows it in strings and comments only)");
  }
}

/// Throws E("file:line: <what> must be a finite number (is nan)") when v is NaN or infinite.
template <class E = std::runtime_error>
void finite(double v, const std::string& file, const toml::node& n, const std::string& what) {
  if (std::isfinite(v)) return;
  std::ostringstream os;
  os << where(file, n) << ": " << what << " must be a finite number (is " << v << ")";
  throw E(os.str());
}

}  // namespace auger::toml_check
