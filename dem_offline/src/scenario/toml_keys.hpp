#pragma once
// Reading TOML tables key by key for the scenario parsers: every error names the file, the line
// and the key; unknown keys and missing required keys are errors. Private to dem_offline/src.
#include <cstdint>
#include <exception>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <vector>
#include <toml++/toml.h>

#include "auger/dem/core/vec3.hpp"

namespace auger::dem::tomlkeys {

/// A table of a scenario file and where it is (for messages): "[system]", "[[mesh]] #2".
class Keys {
 public:
  Keys(const toml::table& table, std::string file, std::string section);

  /// Throws on any key not in `known` (file:line: unknown key 'k' in [section]).
  void allow(std::initializer_list<const char*> known) const;
  bool has(const char* key) const { return t_.get(key) != nullptr; }

  double number(const char* key, double fallback) const;
  double number(const char* key) const;  ///< required
  /// A number > 0 (required when fallback is absent).
  double positive(const char* key, std::optional<double> fallback = std::nullopt) const;
  std::int64_t integer(const char* key, std::int64_t fallback, std::int64_t min = 0) const;
  std::int64_t integer(const char* key) const;  ///< required, >= 0
  bool boolean(const char* key, bool fallback) const;
  std::string string(const char* key, const std::string& fallback) const;
  std::string string(const char* key) const;  ///< required
  /// One of `choices`.
  std::string choice(const char* key, const std::string& fallback, std::initializer_list<const char*> choices) const;
  /// A timestep: 0 (automatic, the fallback) or within kMinDt_s .. kMaxDt_s (run_limits.hpp).
  double dt(const char* key) const;
  /// A thread count: 0 (the default) .. kMaxThreads.
  int threads(const char* key) const;
  /// A fraction of the Rayleigh time within kMinRayleighFraction .. kMaxRayleighFraction.
  double rayleigh_fraction(const char* key, double fallback) const;
  Vec3 vec3(const char* key, const Vec3& fallback) const;
  Vec3 vec3(const char* key) const;  ///< required
  std::vector<double> numbers(const char* key) const;  ///< empty when absent
  /// A sub-table (nullptr when absent); throws when the key is there but not a table.
  const toml::table* table(const char* key) const;
  /// An array of tables (empty when absent).
  std::vector<const toml::table*> tables(const char* key) const;

  /// "file:line: [section] key" for the key (or the table when the key is absent).
  std::string at(const char* key) const;
  /// Throws BadInput<std::runtime_error>("file:line: [section] key what").
  [[noreturn]] void fail(const char* key, const std::string& what) const;
  /// The same for a checked value's error `cause` (errors.hpp rethrow_as_input): a limit stays one.
  [[noreturn]] void fail(const char* key, const std::string& what, const std::exception& cause) const;
  /// The same as OverLimit<std::runtime_error>: a value beyond a documented limit.
  [[noreturn]] void over_limit(const char* key, const std::string& what) const;
  const std::string& file() const { return file_; }
  const std::string& section() const { return section_; }
  const toml::table& raw() const { return t_; }

 private:
  const toml::table& t_;
  std::string file_, section_;
  const toml::node* need(const char* key) const;
};

/// Parses a file; a syntax error becomes BadInput<std::runtime_error> "file:line:column: what"; a
/// folder, a missing or unreadable file IoFailure, by name.
toml::table parse_file(const std::string& path);

/// The [case] kind of a scenario file ("ref160" when there is no [case] or no kind).
std::string case_kind(const toml::table& root, const std::string& file);

}  // namespace auger::dem::tomlkeys
