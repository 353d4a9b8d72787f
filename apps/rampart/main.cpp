// rampart: the command-line tool. main() alone (through ParseAndRun, entry.hpp) turns exceptions
// into messages and exit codes: 0 success, 1 an expected negative outcome a command documents,
// 2 bad input, 3 an internal error.
#include "entry.hpp"
#include "rampart/config.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "rampart: decide when, where and how a modular robot should build a ramp or a bridge to "
      "finish its "
      "task (Tosun et al., ICRA 2018)."};
  app.set_version_flag("--version", std::string("rampart ") + RAMPART_VERSION);
  app.require_subcommand(1);
  bool verbose = false;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "Print debug messages on stderr");
  app.add_flag("-q,--quiet", quiet, "Print only errors on stderr (no progress lines)");

  rampart::cli::Action action;
  rampart::cli::AddMapCommands(app, &action);
  rampart::cli::AddCharacterizeCommands(app, &action);
  rampart::cli::AddViewCommands(app, &action);
  rampart::cli::AddTaskCommands(app, &action);
  rampart::cli::AddLibraryCommands(app, &action);
  rampart::cli::AddSimCommands(app, &action);
  rampart::cli::AddSynthCommands(app, &action);
  rampart::cli::AddRunCommands(app, &action);
  rampart::cli::AddScenarioCommands(app, &action);

  return rampart::cli::ParseAndRun(app, argc, argv, action, quiet, verbose, "rampart");
}
