// Fuzzes the mission log reader behind `rampart view --log` (src/viz): any bytes must load or throw
// InputError; a loaded log must print back as the viewer directory's mission.json and mission.js
// (nlohmann's printer recurses once per level of nesting).
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "rampart/common/error.hpp"
#include "rampart/viz/mission_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rampart::fuzz::ScratchFile file(data, size, "json");
  try {
    const nlohmann::json log = rampart::viz::ReadMissionLog(file.path());
    (void)rampart::viz::MissionScript(log);
  } catch (const rampart::InputError&) {
  }
  return 0;
}
