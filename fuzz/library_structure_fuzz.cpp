// Fuzzes the structure file reader (src/library) against the shipped templates: any text must load
// or throw InputError; a loaded structure must give its plan and description.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "rampart/characterize/template.hpp"
#include "rampart/common/error.hpp"
#include "rampart/library/structure.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<rampart::characterize::Template> templates =
      rampart::characterize::LoadShippedTemplates();
  rampart::fuzz::ScratchFile file(data, size, "yaml");
  try {
    const auto lib = rampart::library::StructureLibrary::Load({file.path()}, templates);
    for (const auto& s : lib.structures()) {
      (void)s.Describe();
      (void)s.AssemblyPlan();
    }
  } catch (const rampart::InputError&) {
  }
  return 0;
}
