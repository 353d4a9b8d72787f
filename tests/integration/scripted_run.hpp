/** @file
 * Scripted situations end to end (tests/integration): a shipped world with one stated error
 * (`script:`, docs/simulation.md "Scripted faults") and no random fault, run through `rampart run`.
 */
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_cli.hpp"
#include "support/test_support.hpp"

namespace rampart::testing {

struct ScriptedRun {
  testing::CliResult cli;
  nlohmann::json log;
};

/** Writes the shipped scenario @p shipped (under data/scenarios) with `script:` @p entries (YAML
 * list items, one per line) into @p dir, its files named absolute. @returns the copy's path. */
inline std::filesystem::path WriteScripted(const std::string& shipped, const std::string& entries,
                                           const std::filesystem::path& dir) {
  const std::filesystem::path source = testing::SourceDir() / "data/scenarios" / shipped;
  std::ifstream in(source);
  std::stringstream text;
  // the scenario's files are named relative to it: make them absolute for the copy
  const std::regex relative(R"(^(task|library|structures):\s*(\S+)(.*)$)");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, m, relative) && std::filesystem::path(m[2].str()).is_relative())
      line = m[1].str() + ": " + (source.parent_path() / m[2].str()).string() + m[3].str();
    text << line << "\n";
  }
  text << "script:\n" << entries;
  const std::filesystem::path scenario = dir / ("scripted-" + shipped);
  std::ofstream(scenario) << text.str();
  return scenario;
}

/** Runs the shipped scenario @p shipped (under data/scenarios) with `script:` @p entries (YAML
 * list items, one per line) and no random fault. */
inline ScriptedRun RunScripted(const std::string& shipped, const std::string& entries,
                               const std::vector<std::string>& extra = {}) {
  const std::filesystem::path dir = testing::TempDir();
  const std::filesystem::path scenario = WriteScripted(shipped, entries, dir);
  ScriptedRun r;
  std::vector<std::string> args{"run",     scenario.string(), "--out", (dir / "out").string(),
                                "--quiet", "--fault-scale",   "0"};
  args.insert(args.end(), extra.begin(), extra.end());
  r.cli = testing::RunCli(args);
  std::ifstream log(dir / "out" / "mission.json");
  if (log) r.log = nlohmann::json::parse(log);
  return r;
}

}  // namespace rampart::testing
