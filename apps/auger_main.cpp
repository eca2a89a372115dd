// auger: the runtime and analysis program (tables, predictions, theory, speed suggestion,
// logger, diagnosis). Thin: every command lives in a library.
#include <exception>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"auger: screw conveyor estimator, plant logger and diagnosis"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "auger 0.1.0");
  auger::cli::register_table_commands(app);
  auger::cli::register_predict_commands(app);
  auger::cli::register_theory_commands(app);
  auger::cli::register_compare_commands(app);
  auger::cli::register_suggest_commands(app);
#ifdef AUGER_HAVE_LOGGER
  auger::cli::register_logger_commands(app);
#endif
#ifdef AUGER_HAVE_WEB
  auger::cli::register_serve_commands(app);
#endif
#ifdef AUGER_HAVE_DIAGNOSIS
  auger::cli::register_diagnose_commands(app);
#endif
  auger::cli::register_demo_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const auger::cli::CommandExit& e) {
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "auger: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
