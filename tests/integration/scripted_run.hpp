/** @file
 * Scripted situations end to end (tests/integration): a shipped world with one stated error
 * (`script:`, docs/simulation.md "Scripted faults") and no random fault, run through `rampart run`.
 */
#pragma once

#include <gtest/gtest.h>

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

/** What a scripted situation adds to a scenario: YAML lines, each ending in a newline. */
struct Situation {
  std::string script;        ///< `script:` list items: stated errors
  std::string objects;       ///< more `world: objects:` items (a box a world event sets down)
  std::string world_events;  ///< `world_events:` list items: changes of the world itself
};

/** Writes the scenario @p source with @p situation into @p dir, its files named absolute.
 * @returns the copy's path. */
inline std::filesystem::path WriteScriptedFrom(const std::filesystem::path& source,
                                               const Situation& situation,
                                               const std::filesystem::path& dir) {
  std::ifstream in(source);
  std::stringstream text;
  // the scenario's files are named relative to it: make them absolute for the copy
  const std::regex relative(R"(^(task|library|structures):\s*(\S+)(.*)$)");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, m, relative) && std::filesystem::path(m[2].str()).is_relative())
      line = m[1].str() + ": " + (source.parent_path() / m[2].str()).string() + m[3].str();
    text << line << "\n";
    if (line == "  objects:") text << situation.objects;
  }
  if (!situation.script.empty()) text << "script:\n" << situation.script;
  if (!situation.world_events.empty()) text << "world_events:\n" << situation.world_events;
  const std::filesystem::path scenario = dir / ("scripted-" + source.filename().string());
  std::ofstream(scenario) << text.str();
  return scenario;
}

/** WriteScriptedFrom for the shipped scenario @p shipped (under data/scenarios). */
inline std::filesystem::path WriteScripted(const std::string& shipped, const Situation& situation,
                                           const std::filesystem::path& dir) {
  return WriteScriptedFrom(testing::SourceDir() / "data/scenarios" / shipped, situation, dir);
}

/** Runs the scenario @p source with @p situation and no random fault. */
inline ScriptedRun RunSituationFrom(const std::filesystem::path& source, const Situation& situation,
                                    const std::vector<std::string>& extra = {}) {
  const std::filesystem::path dir = testing::TempDir();
  const std::filesystem::path scenario = WriteScriptedFrom(source, situation, dir);
  ScriptedRun r;
  std::vector<std::string> args{"run",     scenario.string(), "--out", (dir / "out").string(),
                                "--quiet", "--fault-scale",   "0"};
  args.insert(args.end(), extra.begin(), extra.end());
  r.cli = testing::RunCli(args);
  std::ifstream log(dir / "out" / "mission.json");
  if (log) r.log = nlohmann::json::parse(log);
  return r;
}

/** RunSituationFrom for the shipped scenario @p shipped (under data/scenarios). */
inline ScriptedRun RunSituation(const std::string& shipped, const Situation& situation,
                                const std::vector<std::string>& extra = {}) {
  return RunSituationFrom(testing::SourceDir() / "data/scenarios" / shipped, situation, extra);
}

/** Runs the scenario @p source with `script:` @p entries (YAML list items, one per line) and no
 * random fault. */
inline ScriptedRun RunScriptedFrom(const std::filesystem::path& source, const std::string& entries,
                                   const std::vector<std::string>& extra = {}) {
  return RunSituationFrom(source, Situation{entries, "", ""}, extra);
}

/** RunScriptedFrom for the shipped scenario @p shipped (under data/scenarios). */
inline ScriptedRun RunScripted(const std::string& shipped, const std::string& entries,
                               const std::vector<std::string>& extra = {}) {
  return RunScriptedFrom(testing::SourceDir() / "data/scenarios" / shipped, entries, extra);
}

/** The events of mission.json @p log of kind @p kind, in order. */
inline std::vector<nlohmann::json> Events(const nlohmann::json& log, const std::string& kind) {
  std::vector<nlohmann::json> out;
  for (const auto& e : log["events"])
    if (e["kind"] == kind) out.push_back(e);
  return out;
}

/** The scripted error happened (logged as a fault whose description says it was scripted), and
 * no other fault did. */
inline void ExpectOnlyTheScriptedFault(const nlohmann::json& log, const std::string& kind) {
  const auto faults = Events(log, "fault");
  ASSERT_EQ(faults.size(), 1u) << log["events"].dump().substr(0, 400);
  EXPECT_EQ(faults[0]["fault"], kind);
  EXPECT_EQ(std::string(faults[0]["summary"]).rfind("scripted: ", 0), 0u) << faults[0]["summary"];
}

/** The planner says completed and the world's check of it holds (the robot truly in the zone,
 * the drawers truly open). */
inline void ExpectCompletedAsTheWorldConfirms(const ScriptedRun& r) {
  ASSERT_TRUE(r.log.is_object()) << r.cli.out << r.cli.err;
  EXPECT_EQ(r.cli.exit_code, 0) << r.cli.out << r.cli.err;
  EXPECT_EQ(r.log["verdict"]["outcome"], "completed") << r.log["verdict"].dump();
  if (r.log["verdict"].contains("judgement")) {
    EXPECT_EQ(r.log["verdict"]["judgement"], "completed") << r.log["verdict"].dump();
  }
  const auto& wc = r.log["verdict"]["world_check"];
  ASSERT_TRUE(wc.is_object()) << r.log["verdict"].dump();
  EXPECT_TRUE(wc["confirmed"].get<bool>()) << wc.dump();
  ASSERT_FALSE(wc["checks"].empty());
  for (const auto& c : wc["checks"]) EXPECT_TRUE(c["holds"].get<bool>()) << c.dump();
}

/** Every piece of the bridge truly rests at the tables' height: none fell into the gap. */
inline void ExpectTheBridgeOnTheTables(const nlohmann::json& log) {
  ASSERT_FALSE(log["timeline"].empty());
  int pieces = 0;
  for (const auto& p : log["timeline"].back()["pieces"]) {
    EXPECT_NEAR(double(p["pose"][2]), 0.74, 0.02) << p["id"];
    ++pieces;
  }
  EXPECT_EQ(pieces, 3);
}

}  // namespace rampart::testing
