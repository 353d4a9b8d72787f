// Fuzzes the scenario parser: any text must load or give an InputError, never crash. The task file
// the scenario may name ("t.task") exists in the scratch directory.
#include <filesystem>
#include <fstream>
#include <string>

#include "rampart/common/error.hpp"
#include "rampart/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::path(std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp") /
        "rampart-scenario-fuzz";
    std::filesystem::create_directories(d);
    std::ofstream(d / "t.task") << "visit goal\n";
    return d;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    rampart::sim::ParseScenario(text, "fuzz.yaml", dir);
  } catch (const rampart::InputError&) {
  }
  return 0;
}
