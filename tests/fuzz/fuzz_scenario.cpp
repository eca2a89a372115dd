// libFuzzer target: the DEM scenario readers (REF-160 and general scenario files). Any input
// must load or be refused with std::runtime_error / std::invalid_argument naming the file; the
// reader takes a path, so each input is written to a scratch file first.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "auger/dem/scenario/scenario.hpp"
#include "auger/dem/scenario/scenario_file.hpp"
#include "auger/dem/scenario/scenario_general.hpp"

// Inputs the readers accepted: the seed test checks that the target does more than reject.
std::size_t auger_fuzz_accepted = 0;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/auger-fuzz-scenario-" + std::to_string(getpid()) + ".toml";
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const std::string kind = auger::dem::scenario_file_kind(path);
    if (kind == "general") {
      (void)auger::dem::load_general_scenario(path);
      ++auger_fuzz_accepted;
    } else if (kind == "ref160") {
      (void)auger::dem::load_scenario(path);
      ++auger_fuzz_accepted;
    }
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  std::remove(path.c_str());
  return 0;
}
