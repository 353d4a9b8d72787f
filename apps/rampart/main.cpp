// rampart: the command-line tool. main() alone turns exceptions into messages and exit codes:
// 0 success, 1 an expected negative outcome a command documents, 2 bad input, 3 an internal error.
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/log.hpp"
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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  rampart::SetupLogging(quiet     ? rampart::Verbosity::kQuiet
                        : verbose ? rampart::Verbosity::kVerbose
                                  : rampart::Verbosity::kNormal);
  try {
    return action ? action() : 0;
  } catch (const rampart::InputError& e) {
    std::fprintf(stderr, "rampart: error: %s\n", e.what());
    return 2;
  } catch (const rampart::InternalError& e) {
    std::fprintf(stderr, "rampart: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rampart: error: %s\n", e.what());
    return 2;
  }
}
