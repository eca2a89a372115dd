#include "commands.hpp"

namespace auger::cli {
void register_predict_commands(CLI::App&) {}
}  // namespace auger::cli
