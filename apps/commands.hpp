#pragma once
// Each group of `auger` subcommands registers itself on the CLI11 app; a command parses its
// options, calls a library and prints. Errors are thrown and mapped to exit codes in main.
#include <CLI/CLI.hpp>

#include "command_exit.hpp"

namespace auger::cli {

void register_table_commands(CLI::App& app);    // table info / convert / header / merge
void register_predict_commands(CLI::App& app);  // predict
void register_theory_commands(CLI::App& app);   // theory
void register_suggest_commands(CLI::App& app);  // suggest, pareto
void register_logger_commands(CLI::App& app);   // decode, replay, status, log
void register_diagnose_commands(CLI::App& app); // diagnose, and the measured-data generator
void register_demo_commands(CLI::App& app);     // demo: the main job on the shipped defaults
void register_compare_commands(CLI::App& app);  // compare: models side by side over speed
void register_serve_commands(CLI::App& app);    // serve: the plant page over a logger database

}  // namespace auger::cli
