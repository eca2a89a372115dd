#pragma once
// Helpers for the logger tests: scratch folders under the build tree, a table linear in speed.
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "auger/estimator/table.hpp"

namespace auger::logger::test {

/// A fresh folder under the build tree, removed by the destructor.
struct ScratchDir {
  std::string path;
  explicit ScratchDir(const char* tag) {
    const std::string base = std::string(AUGER_BINARY_DIR) + "/test-scratch";
    std::filesystem::create_directories(base);
    std::string templ = base + "/" + tag + "-XXXXXX";
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    if (mkdtemp(buf.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path = buf.data();
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return path + "/" + name; }
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
}

/// One screw (D, d, s fixed) over n = 0..200 rpm: Q_tph = q_per_rpm n, P_kW = p_per_rpm n.
inline Table linear_table(double q_per_rpm, double p_per_rpm, double L_m = 4.0) {
  Table t;
  t.axes.push_back({"D_mm", "mm", {160.0}});
  t.axes.push_back({"d_mm", "mm", {60.0}});
  t.axes.push_back({"s_mm", "mm", {160.0}});
  TableAxis n{"n_rpm", "rpm", {}};
  for (int rpm = 0; rpm <= 200; rpm += 20) n.values.push_back(rpm);
  t.axes.push_back(n);
  t.channels.push_back({"Q_tph", "tph"});
  t.channels.push_back({"P_kW", "kW"});
  for (double rpm : n.values) {
    t.values.push_back(q_per_rpm * rpm);
    t.values.push_back(p_per_rpm * rpm);
  }
  t.metadata.emplace_back("L_m", std::to_string(L_m));
  return t;
}

}  // namespace auger::logger::test
