// Helpers for the simulator's tests: small worlds written as scenario text.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "rampart/common/error.hpp"
#include "rampart/sim/scenario.hpp"
#include "support/test_support.hpp"

namespace rampart::sim::testing {

/** A temporary directory holding a task file "t.task", for ParseScenario's relative paths. */
inline std::filesystem::path ScenarioDir() {
  const std::filesystem::path dir = rampart::testing::TempDir();
  std::ofstream(dir / "t.task") << "visit goal\n";
  return dir;
}

/** A scenario from @p objects (YAML list items, one per line, each starting "    - ") and @p robot.
 */
inline std::string ScenarioText(const std::string& objects, const std::string& robot,
                                const std::string& extra = "") {
  return "name: test\nseed: 5\ntask: t.task\nworld:\n  objects:" +
         (objects.empty() ? std::string(" []\n") : "\n" + objects) + "robot: " + robot + "\n" +
         extra;
}

inline Scenario Parse(const std::string& text) {
  return ParseScenario(text, "s.yaml", ScenarioDir());
}

/** The message of the InputError @p f throws, or "(no error)". */
template <typename F>
std::string ErrorOf(F&& f) {
  return rampart::testing::InputErrorOf(std::forward<F>(f));
}

}  // namespace rampart::sim::testing
