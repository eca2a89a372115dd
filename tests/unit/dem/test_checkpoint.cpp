// Checkpoint and restart: the restarted run is the straight run, bit for bit; bad files are
// rejected with the file and the fault named.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "auger/dem/core/checkpoint.hpp"
#include "auger/dem/core/system.hpp"
#include "auger/estimator/table_view.hpp"  // crc32_update, the frame's CRC-32

using namespace auger::dem;

namespace {

constexpr double kL = 0.06;  // period along x

MaterialTable mats() {
  MaterialTable t;
  t.add({"p", 1675, 1e7, 0.25});
  t.add({"w", 7800, 1e7, 0.25});
  t.set_pair(0, 0, {0.5, 0.4, 0.05});
  t.set_pair(0, 1, {0.5, 0.4, 0.05});
  return t;
}

// A paddle turning about the periodic x axis inside a tube, an inlet, an outlet and a plane:
// every kind of state a checkpoint holds.
std::unique_ptr<System> build(int threads, std::size_t walls = 3) {
  SystemConfig cfg;
  cfg.periodic = {0, 0.0, kL};
  cfg.dt_s = 2e-5;
  cfg.threads = threads;
  auto sys = std::make_unique<System>(mats(), cfg);
  sys->add_cylinder({{0, 0, 0}, {1, 0, 0}, 0.03, true, 1, "tube"});
  RotatingMesh paddle;
  const int nx = 6;
  for (int i = 0; i < nx; ++i) {
    const double a = kL * i / nx, b = kL * (i + 1) / nx;
    paddle.mesh.add_triangle({a, -0.02, 0}, {b, -0.02, 0}, {b, 0.02, 0});
    paddle.mesh.add_triangle({a, -0.02, 0}, {b, 0.02, 0}, {a, 0.02, 0});
  }
  paddle.mesh.weld(1e-12);
  paddle.omega_rad_s = 6.0;
  paddle.material = 1;
  paddle.name = "paddle";
  sys->add_mesh(paddle);
  if (walls > 2) sys->add_plane({{0, 0, -0.029}, {0, 0, 1}, 1, "floor"});
  InsertSpec s;
  s.region = Region::annulus({0, 0, 0}, {1, 0, 0}, kL, 0.0, 0.03, 3.3, 6.1);
  s.sizes = SizeDistribution::uniform(0.002, 0.0025);
  s.count = 250;
  sys->insert(s);
  Inlet in;
  in.spec.region = Region::box({0.0, -0.01, 0.01}, {kL, 0.01, 0.025});
  in.spec.sizes = SizeDistribution::discrete({0.002, 0.0025}, {0.5, 0.5});
  in.spec.seed = 5;
  in.spec.packing_fraction = 0.15;
  in.rate_kg_s = 0.2;
  in.every_steps = 40;
  sys->add_inlet(in);
  Outlet out;
  out.region = Region::box({0.0, -0.03, -0.03}, {0.01, 0.03, -0.02});
  out.every_steps = 7;
  out.keep_removed = true;
  sys->add_outlet(out);
  sys->add_flow_plane({{0.0, 0, 0}, {1, 0, 0}, "x=0"});
  return sys;
}

struct State {
  std::map<std::uint32_t, std::string> by_id;  // raw bytes of x, v, w, f per particle
  double time = 0, work = 0;
  std::uint64_t steps = 0;
  double plane = 0, outlet = 0, inlet = 0, angle = 0;
  MassLedger ledger;
};

State state(const System& s) {
  State st;
  const Particles& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::string b(4 * sizeof(Vec3), '\0');
    std::memcpy(&b[0], &p.x[i], sizeof(Vec3));
    std::memcpy(&b[sizeof(Vec3)], &p.v[i], sizeof(Vec3));
    std::memcpy(&b[2 * sizeof(Vec3)], &p.w[i], sizeof(Vec3));
    std::memcpy(&b[3 * sizeof(Vec3)], &p.f[i], sizeof(Vec3));
    st.by_id[p.id[i]] = b;
  }
  st.time = s.time_s();
  st.steps = s.steps();
  st.work = s.wall_load(1).work_J;
  st.angle = s.mesh_angle_rad(1);
  st.plane = s.flow_plane_tally(0).mass_kg;
  st.outlet = s.outlet_tally(0).mass_kg;
  st.inlet = s.inlet_tally(0).mass_kg;
  st.ledger = s.mass_ledger();
  return st;
}

std::string path_of(const char* name) { return std::string(AUGER_BINARY_DIR) + "/" + name; }

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void spit(const std::string& p, const std::string& b) { std::ofstream(p, std::ios::binary) << b; }

std::string error_of(System& s, const std::string& file) {
  try {
    s.restore_checkpoint(file);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("N steps straight equal N/2 + checkpoint + restore + N/2, bit for bit") {
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    const std::uint64_t N = 3000;
    auto a = build(threads);
    a->step(N);
    const State sa = state(*a);
    auto b = build(threads);
    b->step(N / 2);
    const std::string file = path_of("dem_unit_checkpoint.bin");
    b->write_checkpoint(file, "runner state");
    auto c = build(threads);
    c->step(0);  // initializes: too late to restore into
    auto d = build(threads);
    CHECK(d->restore_checkpoint(file) == "runner state");
    d->step(N - N / 2);
    const State sd = state(*d);
    CHECK(sa.ledger.removed > 0);      // the outlet worked
    CHECK(sa.ledger.added > 250);      // the inlet worked
    CHECK(sa.plane != 0.0);
    CHECK(sd.steps == sa.steps);
    CHECK(sd.time == sa.time);
    CHECK(sd.angle == sa.angle);
    CHECK(sd.work == sa.work);
    CHECK(sd.plane == sa.plane);
    CHECK(sd.outlet == sa.outlet);
    CHECK(sd.inlet == sa.inlet);
    CHECK(sd.ledger.added == sa.ledger.added);
    CHECK(sd.ledger.removed_kg == sa.ledger.removed_kg);
    CHECK(sd.by_id.size() == sa.by_id.size());
    CHECK(sd.by_id == sa.by_id);
    CHECK_THROWS_AS(c->restore_checkpoint(file), std::logic_error);
    std::remove(file.c_str());
  }
}

TEST_CASE("bad, corrupt, truncated and mismatched checkpoints are rejected with a clear message") {
  auto a = build(1);
  a->step(200);
  const std::string file = path_of("dem_unit_checkpoint_ok.bin");
  a->write_checkpoint(file);
  const std::string good = slurp(file);
  REQUIRE(good.size() > 1000);
  auto message = [&](const std::string& bytes, const char* name) {
    const std::string p = path_of(name);
    spit(p, bytes);
    auto s = build(1);
    const std::string m = error_of(*s, p);
    std::remove(p.c_str());
    CHECK(m.find(p) != std::string::npos);  // names the file
    return m;
  };
  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
  CHECK(message(flipped, "dem_ck_flipped.bin").find("checksum") != std::string::npos);
  CHECK(message(good.substr(0, good.size() - 100), "dem_ck_short.bin").find("truncated") != std::string::npos);
  CHECK(message(good.substr(0, 20), "dem_ck_head.bin").find("truncated") != std::string::npos);
  CHECK(message("hello world, not a checkpoint", "dem_ck_text.bin").find("not an auger-dem checkpoint") !=
        std::string::npos);
  std::string version = good;
  version[8] = 99;
  CHECK(message(version, "dem_ck_version.bin").find("version 99") != std::string::npos);
  CHECK(message(good + "x", "dem_ck_trailing.bin").find("trailing") != std::string::npos);
  // A set-up that differs: one wall fewer.
  auto other = build(1, 2);
  const std::string m = error_of(*other, file);
  CHECK(m.find("3 walls") != std::string::npos);
  CHECK(error_of(*build(1), path_of("dem_ck_missing.bin")).find("cannot open") != std::string::npos);
  std::remove(file.c_str());
}

namespace {

// Values read from a framed file, and written back with its length and CRC set right, as a
// file crafted past the checksum would be.
template <class T>
T value_at(const std::string& s, std::size_t at) {
  T v;
  std::memcpy(&v, s.data() + at, sizeof v);
  return v;
}
template <class T>
std::string with_value(std::string s, std::size_t at, T v) {
  std::memcpy(&s[at], &v, sizeof v);
  const std::uint64_t length = s.size() - 28;
  const std::uint32_t crc = auger::crc32_update(0, reinterpret_cast<const std::uint8_t*>(s.data()) + 28, length);
  std::memcpy(&s[16], &length, sizeof length);
  std::memcpy(&s[24], &crc, sizeof crc);
  return s;
}

}  // namespace

TEST_CASE("a checkpoint whose counts or values cannot be is refused, before anything is sized by them") {
  auto a = build(1);
  a->step(200);
  const std::string file = path_of("dem_unit_checkpoint_values.bin");
  a->write_checkpoint(file);
  const std::string good = slurp(file);
  std::remove(file.c_str());
  // Offsets in the payload (System::save_engine, save_regions): past the names and walls.
  std::size_t at = 28;
  at += 8 + value_at<std::uint64_t>(good, at) + 4 + 8;  // payload name, engine tag, material count
  const auto walls = value_at<std::uint64_t>(good, at);
  at += 8;
  for (std::uint64_t w = 0; w < walls; ++w) at += 1 + 8 + value_at<std::uint64_t>(good, at + 1);
  at += sizeof(int) + 2 * 8 + 5 * 8 + 3 * 8 + 4 + 1;  // periodic box, clock, counters, ledger, next id, pending
  const std::size_t threads_at = at, r_max_at = at + 4, first_x_at = at + 4 + 2 * 8 + 8;
  std::size_t removed_at = good.rfind(std::string("1NGR", 4)) + 4 + 8;  // the regions tag, one inlet
  removed_at += 8 + value_at<std::uint64_t>(good, removed_at) + 5 * 8 + 32 + 8;  // its state; one outlet
  removed_at += 8 + value_at<std::uint64_t>(good, removed_at) + 32;
  REQUIRE(value_at<std::int32_t>(good, threads_at) == 1);
  REQUIRE(value_at<std::uint64_t>(good, removed_at) < 1000);
  auto message = [&](const std::string& bytes) {
    const std::string p = path_of("dem_ck_values.bin");
    spit(p, bytes);
    auto s = build(0);  // the thread count of the file is kept
    const std::string m = error_of(*s, p);
    std::remove(p.c_str());
    CHECK(m.find(p) != std::string::npos);
    return m;
  };
  // Found by tests/fuzz/fuzz_checkpoint.cpp: these sized a buffer of 2^31 threads, or 2^40 removed particles.
  CHECK(message(with_value<std::int32_t>(good, threads_at, 0x7fffffff)).find("2147483647 threads, not 1 .. 1024") !=
        std::string::npos);
  CHECK(message(with_value<std::uint64_t>(good, removed_at, 1ull << 40)).find("removed particles: count 1099511627776") !=
        std::string::npos);
  CHECK(message(with_value<double>(good, r_max_at, std::nan(""))).find("r_max nan m is not a radius") != std::string::npos);
  // Found by review: the mesh bins coarsened for ever over an infinite span.
  CHECK(message(with_value<double>(good, r_max_at, 1e308)).find("does not fit mesh 'paddle'") != std::string::npos);
  CHECK(message(with_value<double>(good, first_x_at, std::numeric_limits<double>::infinity())).find("position, velocity, force or torque is NaN") !=
        std::string::npos);
  // The same bytes framed again unchanged still restore: the offsets above are those fields.
  spit(file, with_value<std::int32_t>(good, threads_at, 1));
  CHECK(error_of(*build(0), file).empty());
  std::remove(file.c_str());
}

TEST_CASE("a restarted run's series is cut back to its length at the checkpoint; a shorter one is refused") {
  const std::string p = path_of("dem_ck_series.csv");
  {
    std::ofstream f;
    CHECK(open_series(f, p, 0));  // new: the caller writes the header
    f << "t_s,x\n0.1,1\n";
    CHECK(series_bytes(f, p) == 12);
    f << "0.2,2\n";  // written after the checkpoint, before a kill
  }
  {
    std::ofstream f;
    CHECK_FALSE(open_series(f, p, 12));
    f << "0.2,3\n";
  }
  CHECK(slurp(p) == "t_s,x\n0.1,1\n0.2,3\n");
  std::ofstream f;
  CHECK_THROWS_WITH_AS(open_series(f, p, 1000), doctest::Contains("held 1000 bytes at the checkpoint"), std::runtime_error);
  CHECK(slurp(p) == "t_s,x\n0.1,1\n0.2,3\n");  // nothing changed
  std::remove(p.c_str());
}
