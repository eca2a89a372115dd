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

/// Throws E("file:line: <what> must be a finite number (is nan)") when v is NaN or infinite.
template <class E = std::runtime_error>
void finite(double v, const std::string& file, const toml::node& n, const std::string& what) {
  if (std::isfinite(v)) return;
  std::ostringstream os;
  os << where(file, n) << ": " << what << " must be a finite number (is " << v << ")";
  throw E(os.str());
}

}  // namespace auger::toml_check
