#include "commands.hpp"

namespace auger::cli {
void register_table_commands(CLI::App&) {}
}  // namespace auger::cli
