#include "toml_keys.hpp"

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

void Keys::fail(const char* key, const std::string& what) const { throw std::runtime_error(at(key) + " " + what); }

void Keys::allow(std::initializer_list<const char*> known) const {
  std::set<std::string> k(known.begin(), known.end());
  for (const auto& [name, node] : t_)
    if (!k.count(std::string(name.str())))
      throw std::runtime_error(line_of(file_, node) + ": unknown key '" + std::string(name.str()) + "' in " + section_);
}

const toml::node* Keys::need(const char* key) const {
  const toml::node* n = t_.get(key);
  if (!n) throw std::runtime_error(line_of(file_, t_) + ": " + section_ + " needs the key '" + key + "'");
  return n;
}

double Keys::number(const char* key, double fallback) const { return has(key) ? number(key) : fallback; }

double Keys::number(const char* key) const {
  const toml::node* n = need(key);
  if (!n->is_number()) fail(key, "must be a number");
  return *n->value<double>();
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
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw std::runtime_error(os.str());
  }
}

std::string case_kind(const toml::table& root, const std::string& file) {
  const toml::table* c = root["case"].as_table();
  if (!c) return "ref160";
  return Keys(*c, file, "[case]").string("kind", "ref160");
}

}  // namespace auger::dem::tomlkeys
