// Placeholder registration: this command group is being built.
#include "commands.hpp"

namespace auger::cli {
void register_suggest_commands(CLI::App&) {}
}  // namespace auger::cli
