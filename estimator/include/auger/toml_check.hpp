#pragma once
/// Checks shared by the TOML readers of the workstation parts (the DEM scenario files and the
/// logger's plant files): unknown keys and sections are errors that name the file, the line and
/// the key, and numbers must be finite. Header-only and workstation-only: the estimator itself
/// does not use it and does not link toml++; a target that includes it links toml++.
#include <cmath>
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

/// Refuses, before toml++ parses `text`, what that parser does not refuse cleanly: a NUL byte,
/// a byte above 0x7F outside strings and comments, and a table header that does not start with a key character or a quote (`[,monitor]`,
/// `[# x]`): toml++ 3 assumes it does (TOML_ASSERT_ASSUME in parse_key: an assertion in a debug
/// build, undefined behaviour in a release one). Headers are found by tracking the depth of
/// arrays over lines (strings and comments skipped; multi-line strings are not told apart).
/// Throws E("file:line: ...").
template <class E = std::runtime_error>
void refuse_unparseable(std::string_view text, const std::string& file) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\0') throw E(file + ":" + std::to_string(line) + ": a NUL byte: not a TOML text file");
    if (text[i] == '\n') ++line;
  }
  // Table headers are the lines that start with '[' outside a value (an array may go on over
  // several lines: its depth is tracked, outside strings and comments).
  line = 1;
  int depth = 0;
  for (std::size_t pos = 0; pos <= text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::size_t i = text.find_first_not_of(" \t", pos);
    if (depth == 0 && i < end && text[i] == '[') {
      ++i;
      if (i < end && text[i] == '[') ++i;
      while (i < end && (text[i] == ' ' || text[i] == '\t')) ++i;
      const char c = i < end ? text[i] : '\n';
      const bool key = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                       c == '-' || c == '"' || c == '\'' || c == ']';
      if (!key) {
        throw E(file + ":" + std::to_string(line) + ": a table header must start with a key" +
                (c == '\n' || c == '\r' ? std::string() : ", not '" + std::string(1, c) + "'"));
      }
    }
    // Outside strings and comments TOML has only ASCII: toml++ 3 reaches an unreachable point
    // (undefined behaviour) classifying some other code points as whitespace there.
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
      } else if (static_cast<unsigned char>(c) >= 0x80) {
        throw E(file + ":" + std::to_string(line) + ": a character outside a string or comment that TOML does not allow");
      } else if (c == '[') {
        ++depth;
      } else if (c == ']' && depth > 0) {
        --depth;
      }
    }
    pos = end + 1;
    ++line;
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
