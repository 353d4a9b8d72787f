// Runs the rampart command-line tool from a test and captures what it printed.
#pragma once

#include <string>
#include <vector>

namespace rampart::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/** Runs build/bin/rampart with @p args (each passed as one shell-quoted word). */
CliResult RunCli(const std::vector<std::string>& args);

}  // namespace rampart::testing
