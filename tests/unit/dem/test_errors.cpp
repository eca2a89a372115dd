// The typed errors of the DEM library (errors.hpp): bad input, a refused limit, an I/O failure
// and an unstable run are told apart by type, and each is still the std exception its site
// threw before, with the same message.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "auger/dem/core/checkpoint.hpp"
#include "auger/dem/errors.hpp"
#include "auger/dem/contact/material.hpp"
#include "auger/dem/walls/mesh.hpp"
#include "auger/dem/core/run_limits.hpp"
#include "auger/dem/scenario/scenario.hpp"
#include "auger/dem/scenario/scenario_file.hpp"
#include "auger/dem/core/system.hpp"
#include "validation/dem_test_util.hpp"

using namespace auger::dem;
using auger::dem::testing::write_scratch;

namespace {

// Runs f and returns the message of the Kind it threw; a check fails when f throws nothing or
// something else.
template <class Kind, class F>
std::string thrown_as(F&& f) {
  try {
    f();
  } catch (const Kind& e) {
    return e.what();
  } catch (const std::exception& e) {
    FAIL_CHECK("threw another kind: " << e.what());
    return {};
  }
  FAIL_CHECK("no error");
  return {};
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("a bad key in a scenario file is an InputError, still a std::runtime_error, named by file and line") {
  const std::string bad = write_scratch("dem_err_key.toml", "[run]\nspeed_rpm = 30\nspeed = 4\n");
  const std::string w = thrown_as<InputError>([&] { (void)load_scenario(bad); });
  CHECK(contains(w, "dem_err_key.toml:3"));
  CHECK(contains(w, "unknown key 'speed'"));
  CHECK_THROWS_AS(load_scenario(bad), std::runtime_error);  // what callers caught before
  // Not a limit, not I/O: a caller that acts on those does not take it for one.
  try {
    (void)load_scenario(bad);
  } catch (const Error& e) {
    CHECK(dynamic_cast<const LimitError*>(&e) == nullptr);
    CHECK(dynamic_cast<const IoError*>(&e) == nullptr);
  }
  // The readers of the other kinds (Keys, toml_keys.cpp) and a syntax error alike.
  const std::string section = write_scratch(
      "dem_err_section.toml", "[case]\nkind = \"periodic_section\"\nD_mm = 160\nd_mm = 70\ns_mm = 75\nfill = 0.3\nfil = 1\n");
  CHECK(contains(thrown_as<InputError>([&] { (void)check_scenario_file(section); }), "dem_err_section.toml:7"));
  const std::string syntax = write_scratch("dem_err_syntax.toml", "[run\n");
  (void)thrown_as<InputError>([&] { (void)check_scenario_file(syntax); });
  std::remove(bad.c_str());
  std::remove(section.c_str());
  std::remove(syntax.c_str());
}

TEST_CASE("an absurd thread count or timestep is a LimitError, which is an InputError") {
  const std::string threads = write_scratch("dem_err_threads.toml", "[run]\nthreads = 100000\n");
  CHECK(contains(thrown_as<LimitError>([&] { (void)load_scenario(threads); }), "threads must be within 0 .. 1024"));
  CHECK_THROWS_AS(load_scenario(threads), InputError);
  const std::string dt = write_scratch(
      "dem_err_dt.toml", "[case]\nkind = \"periodic_section\"\nD_mm = 160\nd_mm = 70\ns_mm = 75\nfill = 0.3\n"
                         "[run]\ndt_s = 1e-300\n");
  CHECK(contains(thrown_as<LimitError>([&] { (void)check_scenario_file(dt); }), "dt_s must be 0 (automatic) or within"));
  CHECK_THROWS_AS(check_threads(-1, "x"), std::runtime_error);
  (void)thrown_as<LimitError>([] { check_threads(kMaxThreads + 1, "--threads"); });
  (void)thrown_as<LimitError>([] { (void)run_steps(1e6, 1e-9, "run"); });
  // A negative run time is wrong, not too large.
  try {
    (void)run_steps(-1.0, 1e-5, "run");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(dynamic_cast<const LimitError*>(&e) == nullptr);
  }
  std::remove(threads.c_str());
  std::remove(dt.c_str());
}

TEST_CASE("a file that cannot be opened or written is an IoError; a corrupt one is bad input") {
  const std::string missing = std::string(AUGER_BINARY_DIR) + "/dem_err_no_such_file.toml";
  std::remove(missing.c_str());
  CHECK(contains(thrown_as<IoError>([&] { (void)check_scenario_file(missing); }), "no such file"));
  CHECK_THROWS_AS(check_scenario_file(missing), std::runtime_error);
  (void)thrown_as<IoError>([&] { (void)read_stl(std::string(AUGER_BINARY_DIR) + "/dem_err_no_such.stl"); });
  (void)thrown_as<IoError>([&] { (void)read_checkpoint_file(missing); });
  TriangleMesh m;
  m.add_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  (void)thrown_as<IoError>([&] { write_stl(m, std::string(AUGER_BINARY_DIR) + "/no_such_dir/x.stl"); });
  // A file that opens but is not a checkpoint says something wrong: input, not I/O.
  const std::string junk = write_scratch("dem_err_junk.ckpt", "not a checkpoint");
  CHECK(contains(thrown_as<InputError>([&] { (void)read_checkpoint_file(junk); }), "bad magic"));
  std::remove(junk.c_str());
}

TEST_CASE("a checked value keeps its std::invalid_argument and is an InputError; a limit rethrown with its line stays one") {
  MaterialTable t;
  CHECK_THROWS_AS(t.add({"p", -1.0, 1e7, 0.25}), std::invalid_argument);
  CHECK(contains(thrown_as<InputError>([&] { t.add({"p", -1.0, 1e7, 0.25}); }), "density must be > 0"));
  const OverLimit<std::invalid_argument> limit("mesh: too many");
  CHECK_THROWS_AS(rethrow_as_input(limit, "f.toml:3: mesh: too many"), LimitError);
  CHECK_THROWS_AS(rethrow_as_input(limit, "f.toml:3: mesh: too many"), std::runtime_error);
  const std::invalid_argument plain("radius must be > 0");
  try {
    rethrow_as_input(plain, "f.toml:4: radius must be > 0");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "f.toml:4: radius must be > 0");
    CHECK(dynamic_cast<const LimitError*>(&e) == nullptr);
  }
}

TEST_CASE("a run whose state turns non-finite stops with UnstableRun") {
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, 0};
  MaterialTable t;
  t.add({"p", 1675, 1e7, 0.25});
  t.set_pair(0, 0, {0.5, 0.3, 0.0});
  System sys(t, cfg);
  sys.add_particle({0, 0, 0}, {std::numeric_limits<double>::infinity(), 0, 0}, 0.003, 0);
  CHECK(contains(thrown_as<UnstableRun>([&] { sys.step(10); }), "not finite"));
}
