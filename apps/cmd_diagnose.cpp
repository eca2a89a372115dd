// Placeholder registration: this command group is being built.
#include "commands.hpp"

namespace auger::cli {
void register_diagnose_commands(CLI::App&) {}
}  // namespace auger::cli
