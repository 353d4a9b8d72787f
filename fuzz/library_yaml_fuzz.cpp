// Fuzzes the robot design library reader (src/library): any text must load or throw InputError;
// a loaded library must answer queries and describe itself.
#include <cstdint>
#include <string>

#include "rampart/common/error.hpp"
#include "rampart/library/design_library.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rampart::library::DesignLibrary lib =
        rampart::library::DesignLibrary::Parse(text, "fuzz.yaml");
    (void)lib.Describe();
    (void)lib.Check();
    for (const auto& c : lib.configurations()) {
      for (const auto& a : lib.actions()) (void)lib.Resolve(c.name, a);
    }
  } catch (const rampart::InputError&) {
  }
  return 0;
}
