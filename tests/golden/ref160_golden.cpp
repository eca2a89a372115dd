// The short REF-160 golden (ref160_golden.hpp): the run from the shared start state, its digest
// and the table with provenance.
#include "ref160_golden.hpp"

#include <stdexcept>

#include "auger/dem/scenario/ref160.hpp"
#include "contact_golden.hpp"

namespace auger::test::golden {

using namespace auger::dem;

Digest ref160_digest(const std::string& case_dir, int threads) {
  Ref160Options o;
  o.case_dir = case_dir;
  o.threads = threads;
  Ref160System c = make_ref160(o);
  System& sys = *c.system;
  sys.initialize();
  sys.step(kRef160Steps);
  const Particles& p = sys.particles();
  // Summed in id order, whatever order the engine keeps the particles in.
  std::vector<std::size_t> by_id(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.id[i] >= p.size()) throw std::logic_error("REF-160 golden: particle ids are not 0 .. n-1");
    by_id[p.id[i]] = i;
  }
  Vec3 sx{}, sv{}, sw{};
  for (std::size_t k : by_id) {
    sx += p.x[k];
    sv += p.v[k];
    sw += p.w[k];
  }
  const WallLoad& screw = sys.wall_load(c.screw_wall);
  const WallLoad& tube = sys.wall_load(c.tube_wall);
  Digest d = {{"particles", static_cast<double>(p.size())},
              {"steps", static_cast<double>(sys.steps())},
              {"neighbour_list_builds", static_cast<double>(sys.rebuilds())},
              {"contacts", static_cast<double>(sys.contact_count())}};
  auto add = [&](const std::string& name, const Vec3& v) {
    d.emplace_back(name + ".x", v.x);
    d.emplace_back(name + ".y", v.y);
    d.emplace_back(name + ".z", v.z);
  };
  add("sum_x_m", sx);
  add("sum_v_m_s", sv);
  add("sum_w_rad_s", sw);
  d.emplace_back("screw_axial_torque_N_m", screw.axial_torque_N_m);
  d.emplace_back("screw_rolling_torque_N_m", screw.rolling_torque_N_m);
  add("screw_force_N", screw.force_N);
  d.emplace_back("screw_angle_rad", sys.mesh_angle_rad(c.screw_wall));
  add("tube_force_N", tube.force_N);
  d.emplace_back("screw_contacts", static_cast<double>(screw.contacts));
  d.emplace_back("tube_contacts", static_cast<double>(tube.contacts));
  d.emplace_back("kinetic_energy_J", sys.kinetic_energy_J());
  return d;
}

Table ref160_table(const std::vector<Digest>& digests, const std::string& commit) {
  Table t;
  t.comments = {
      "made by: this engine (auger), git " + commit +
          ", tests/golden/ref160_golden.cpp through tests/golden/write_golden.cpp",
      "regenerate (from the checkout's root, the case found by $AUGER_REF160_DIR or ../shared/cases/REF-160): " +
          std::string(kRegenerateCommand),
      "checked by: ctest -R dem_golden_ref160_short (tests/golden/test_golden_ref160_short.cpp); bit for bit on "
      "x86-64, relative 1e-12 elsewhere",
      "run: REF-160 (shared/cases/REF-160: screw.stl.gz, settled_xyz.txt.gz) built by make_ref160 with its defaults "
      "(50 rpm, dt 2.66e-5 s, the README's cement materials, rolling cdt, energy off), " +
          std::to_string(kRef160Steps) + " steps from the settled start state",
      "threads: each column is one thread count; they differ (the pair forces of the threads are summed in another "
      "order), and each is the same run to run (the sums are in thread order)",
      "quantities: the neighbour-list builds, the contact count, sums over all particles in id order (sum_x_m, "
      "sum_v_m_s, sum_w_rad_s), the screw's and the tube's loads of the last step, the screw's angle, the kinetic "
      "energy; %.17g",
  };
  t.columns = {"quantity"};
  for (std::size_t k = 0; k < digests.size(); ++k) t.columns.push_back("threads_" + std::to_string(kRef160Threads[k]));
  if (digests.empty()) return t;
  for (std::size_t q = 0; q < digests[0].size(); ++q) {
    std::vector<std::string> row = {digests[0][q].first};
    for (const Digest& d : digests) {
      if (d.size() != digests[0].size() || d[q].first != digests[0][q].first)
        throw std::logic_error("REF-160 golden: digests of different quantities");
      row.push_back(format_number(d[q].second));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace auger::test::golden
