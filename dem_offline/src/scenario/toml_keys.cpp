// The key-by-key TOML reader of the scenario parsers (toml_keys.hpp): typed, range-checked reads
// whose errors name file, line and key, and a scenario file parsed whole with its [case] kind.
#include "scenario/toml_keys.hpp"

#include "auger/dem/errors.hpp"
#include "auger/dem/core/run_limits.hpp"
#include "auger/toml_check.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace auger::dem::tomlkeys {

namespace {
std::string line_of(const std::string& file, const toml::node& n) {
  std::ostringstream os;
  os << file << ":" << n.source().begin.line;
  return os.str();
}
}  // namespace

Keys::Keys(const toml::table& table, std::string file, std::string section)
    : t_(table), file_(std::move(file)), section_(std::move(section)) {}

std::string Keys::at(const char* key) const {
  const toml::node* n = t_.get(key);
  return (n ? line_of(file_, *n) : line_of(file_, t_)) + ": " + section_ + " " + key;
}

void Keys::fail(const char* key, const std::string& what) const { throw BadInput<std::runtime_error>(at(key) + " " + what); }

void Keys::fail(const char* key, const std::string& what, const std::exception& cause) const {
  rethrow_as_input(cause, at(key) + " " + what);
}

void Keys::over_limit(const char* key, const std::string& what) const {
  throw OverLimit<std::runtime_error>(at(key) + " " + what);
}

void Keys::allow(std::initializer_list<const char*> known) const {
  toml_check::unknown_keys<BadInput<std::runtime_error>>(t_, file_, section_, std::set<std::string>(known.begin(), known.end()));
}

const toml::node* Keys::need(const char* key) const {
  const toml::node* n = t_.get(key);
  if (!n) throw BadInput<std::runtime_error>(line_of(file_, t_) + ": " + section_ + " needs the key '" + key + "'");
  return n;
}

double Keys::number(const char* key, double fallback) const { return has(key) ? number(key) : fallback; }

double Keys::number(const char* key) const {
  const toml::node* n = need(key);
  if (!n->is_number()) fail(key, "must be a number");
  const double v = *n->value<double>();
  if (!std::isfinite(v)) fail(key, "must be a finite number (is " + std::to_string(v) + ")");
  return v;
}

double Keys::positive(const char* key, std::optional<double> fallback) const {
  if (!has(key) && fallback) return *fallback;
  const double v = number(key);
  if (!(v > 0.0)) fail(key, "must be > 0 (is " + std::to_string(v) + ")");
  return v;
}

std::int64_t Keys::integer(const char* key, std::int64_t fallback, std::int64_t min) const {
  if (!has(key)) return fallback;
  const toml::node* n = t_.get(key);
  if (!n->is_integer()) fail(key, "must be an integer");
  const auto v = *n->value<std::int64_t>();
  if (v < min) fail(key, "must be >= " + std::to_string(min));
  return v;
}

std::int64_t Keys::integer(const char* key) const {
  need(key);
  return integer(key, 0, 0);
}

bool Keys::boolean(const char* key, bool fallback) const {
  const toml::node* n = t_.get(key);
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, "must be true or false");
  return *n->value<bool>();
}

std::string Keys::string(const char* key, const std::string& fallback) const { return has(key) ? string(key) : fallback; }

std::string Keys::string(const char* key) const {
  const toml::node* n = need(key);
  if (!n->is_string()) fail(key, "must be a string");
  return *n->value<std::string>();
}

std::string Keys::choice(const char* key, const std::string& fallback, std::initializer_list<const char*> choices) const {
  const std::string v = string(key, fallback);
  std::string list;
  for (const char* c : choices) {
    if (v == c) return v;
    list += list.empty() ? c : std::string(", ") + c;
  }
  fail(key, "'" + v + "' is not one of " + list);
}

Vec3 Keys::vec3(const char* key, const Vec3& fallback) const { return has(key) ? vec3(key) : fallback; }

Vec3 Keys::vec3(const char* key) const {
  const toml::node* n = need(key);
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3) fail(key, "must be an array of 3 numbers");
  double v[3];
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(*a)[i].is_number()) fail(key, "must be an array of 3 numbers");
    v[i] = *(*a)[i].value<double>();
    if (!std::isfinite(v[i])) fail(key, "must hold finite numbers (is " + std::to_string(v[i]) + ")");
  }
  return {v[0], v[1], v[2]};
}

std::vector<double> Keys::numbers(const char* key) const {
  std::vector<double> out;
  const toml::node* n = t_.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of numbers");
  for (const toml::node& e : *a) {
    if (!e.is_number()) fail(key, "must hold numbers only");
    out.push_back(*e.value<double>());
    if (!std::isfinite(out.back())) fail(key, "must hold finite numbers (is " + std::to_string(out.back()) + ")");
  }
  return out;
}

const toml::table* Keys::table(const char* key) const {
  const toml::node* n = t_.get(key);
  if (!n) return nullptr;
  if (!n->is_table()) fail(key, "must be a table");
  return n->as_table();
}

std::vector<const toml::table*> Keys::tables(const char* key) const {
  std::vector<const toml::table*> out;
  const toml::node* n = t_.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of tables ([[" + std::string(key) + "]])");
  for (const toml::node& e : *a) {
    if (!e.is_table()) fail(key, "must be an array of tables ([[" + std::string(key) + "]])");
    out.push_back(e.as_table());
  }
  return out;
}

toml::table parse_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoFailure(path + ": is a folder, not a scenario file");
  if (!std::filesystem::exists(path, ec)) throw IoFailure(path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoFailure(path + ": cannot open");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  toml_check::refuse_unparseable<BadInput<std::runtime_error>>(text, path);
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw BadInput<std::runtime_error>(os.str());
  }
}

double Keys::dt(const char* key) const {
  const double v = number(key, 0.0);
  if (v != 0.0 && !(v >= kMinDt_s && v <= kMaxDt_s)) {
    std::ostringstream os;
    os << "must be 0 (automatic) or within " << kMinDt_s << " .. " << kMaxDt_s << " s (is " << v << ")";
    over_limit(key, os.str());
  }
  return v;
}

int Keys::threads(const char* key) const {
  const std::int64_t v = integer(key, 0);
  if (v > kMaxThreads) over_limit(key, "must be at most " + std::to_string(kMaxThreads) + " (is " + std::to_string(v) + ")");
  return static_cast<int>(v);
}

double Keys::rayleigh_fraction(const char* key, double fallback) const {
  const double v = positive(key, fallback);
  if (v < kMinRayleighFraction || v > kMaxRayleighFraction) {
    std::ostringstream os;
    os << "must be within " << kMinRayleighFraction << " .. " << kMaxRayleighFraction << " (is " << v << ")";
    over_limit(key, os.str());
  }
  return v;
}

std::string case_kind(const toml::table& root, const std::string& file) {
  const toml::table* c = root["case"].as_table();
  if (!c) return "ref160";
  return Keys(*c, file, "[case]").string("kind", "ref160");
}

}  // namespace auger::dem::tomlkeys
