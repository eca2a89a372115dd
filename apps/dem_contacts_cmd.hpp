#pragma once
// `auger-dem contacts FILE --case case.json [--from-s T] [--json]`: the census of a screw's wall
// contacts (auger/dem/measure/contact_census.hpp) from either code's contact file: the torque split
// over flight faces, rim and shaft, and the spheres pinched under the rim. The geometry, the
// timestep and the window's start come from the case.json that `auger-dem export liggghts`
// writes beside the deck.
#include <CLI/CLI.hpp>

#include <ostream>
#include <string>

namespace auger::dem_cli {

class ContactsCommand {
 public:
  /// Adds the `contacts` subcommand to app, run by its callback; the object must outlive app's parsing.
  explicit ContactsCommand(CLI::App& app);
  ContactsCommand(const ContactsCommand&) = delete;
  ContactsCommand& operator=(const ContactsCommand&) = delete;

  /// Reads the case and the contacts and prints the census. Throws std::runtime_error naming
  /// the file (and key or line) of a fault.
  void run(std::ostream& out) const;

 private:
  CLI::App* sub_ = nullptr;
  std::string file_, case_json_;
  double from_s_ = -1.0;
  bool json_ = false;
};

}  // namespace auger::dem_cli
