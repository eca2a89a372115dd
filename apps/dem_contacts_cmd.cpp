// `auger-dem contacts FILE` (dem_contacts_cmd.hpp): the census geometry and window read from the
// exported case.json, with the key named when one is missing; then the groups as a table or JSON.
#include "dem_contacts_cmd.hpp"

#include <iostream>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "auger/dem/measure/contact_census.hpp"
#include "auger/dem/errors.hpp"

namespace auger::dem_cli {

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw dem::IoFailure(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw dem::BadInput<std::runtime_error>(path + ": " + e.what());
  }
}

template <class T>
T field(const nlohmann::json& j, const std::string& path, const char* key) {
  if (!j.contains(key))
    throw dem::BadInput<std::runtime_error>(path + ": no key '" + key + "' (written by auger-dem export liggghts)");
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw dem::BadInput<std::runtime_error>(path + ": key '" + key + "' has the wrong type");
  }
}

dem::Vec3 vec(const nlohmann::json& j, const std::string& path, const char* key) {
  const auto v = field<std::vector<double>>(j, path, key);
  if (v.size() != 3) throw dem::BadInput<std::runtime_error>(path + ": key '" + key + "' needs 3 numbers");
  return {v[0], v[1], v[2]};
}

nlohmann::json group_json(const dem::CensusGroup& g) {
  return {{"contacts", g.contacts}, {"spheres", g.spheres}, {"torque_N_m", g.torque_N_m}, {"normal_N", g.normal_N},
          {"tangential_N", g.tangential_N}, {"mobilised_friction", g.mobilised}};
}

}  // namespace

ContactsCommand::ContactsCommand(CLI::App& app) {
  sub_ = app.add_subcommand("contacts", "where the screw torque comes from: a contact file's split over flight faces, "
                                        "rim and shaft, and the spheres pinched under the rim");
  sub_->add_option("file", file_, "contacts CSV (auger-dem run --contacts) or LIGGGHTS contacts.dump")->required();
  sub_->add_option("--case", case_json_, "case.json of the exported case (geometry, timestep, window)")->required();
  sub_->add_option("--from-s", from_s_, "start of the window, s (default: the case's start + warm-up)");
  sub_->add_flag("--json", json_, "print JSON");
  sub_->callback([this] { run(std::cout); });
}

void ContactsCommand::run(std::ostream& out) const {
  const nlohmann::json c = read_json(case_json_);
  if (!c.contains("census"))
    throw dem::BadInput<std::runtime_error>(case_json_ + ": no key 'census' (export again with this auger-dem)");
  const nlohmann::json& g = c.at("census");
  dem::CensusGeometry geo;
  geo.axis_point = vec(g, case_json_, "axis_point");
  geo.axis_dir = vec(g, case_json_, "axis_dir");
  geo.rim_radius_m = field<double>(g, case_json_, "rim_radius_m");
  geo.shaft_radius_m = field<double>(g, case_json_, "shaft_radius_m");
  geo.trough_radius_m = field<double>(g, case_json_, "trough_radius_m");
  geo.u_trough = field<bool>(g, case_json_, "u_trough");
  geo.particle_radius_m = field<double>(g, case_json_, "particle_radius_m");
  const double from = from_s_ >= 0 ? from_s_ : field<double>(c, case_json_, "start_s") + field<double>(c, case_json_, "warmup_s");
  const dem::ContactCensus s = dem::census_of_contacts(file_, geo, from, field<double>(c, case_json_, "dt_s"),
                                                       field<int>(g, case_json_, "screw_mesh_index"),
                                                       field<double>(c, case_json_, "start_s"));
  if (json_) {
    out << nlohmann::json{{"file", file_}, {"samples", s.samples}, {"from_s", s.from_s}, {"to_s", s.to_s},
                          {"flight", group_json(s.flight)}, {"rim", group_json(s.rim)}, {"shaft", group_json(s.shaft)},
                          {"all", group_json(s.all)}, {"pinched", group_json(s.pinched)}}.dump(2)
        << "\n";
    return;
  }
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%s: %zu samples, t = %.4f .. %.4f s\n", file_.c_str(), s.samples, s.from_s, s.to_s);
  out << buf << "  group          contacts  spheres   torque N m   mean F_n N   mean F_t N   F_t/F_n\n";
  const std::pair<const char*, const dem::CensusGroup*> rows[] = {
      {"flight faces", &s.flight}, {"rim", &s.rim}, {"shaft", &s.shaft}, {"all", &s.all}, {"pinched (rim)", &s.pinched}};
  for (const auto& [name, grp] : rows) {
    std::snprintf(buf, sizeof(buf), "  %-13s %9.1f %8.1f %12.4f %12.3f %12.3f %9.3f\n", name, grp->contacts, grp->spheres, grp->torque_N_m,
                  grp->normal_N, grp->tangential_N, grp->mobilised);
    out << buf;
  }
}

}  // namespace auger::dem_cli
