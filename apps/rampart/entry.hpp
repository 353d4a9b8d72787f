/** @file
 * What the two programs' main() share (rampart, rampart-synth): parse, set the logging up, run the
 * chosen command, and turn exceptions into messages and exit codes (0 success, 1 an expected
 * negative outcome a command documents, 2 bad input, 3 an internal error).
 */
#pragma once

#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/log.hpp"

namespace rampart::cli {

/** Parses @p argv into @p app (a parse error: CLI11's message, exit 2; --help: 0), then runs
 * @p action, its errors printed on stderr prefixed by @p program. */
inline int ParseAndRun(CLI::App& app, int argc, char** argv, const Action& action,
                       const bool& quiet, const bool& verbose, const char* program) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  SetupLogging(quiet ? Verbosity::kQuiet : verbose ? Verbosity::kVerbose : Verbosity::kNormal);
  try {
    return action ? action() : 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 2;
  } catch (const InternalError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 2;
  }
}

}  // namespace rampart::cli
