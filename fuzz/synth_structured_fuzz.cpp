// Fuzzes the .structuredslugs reader: any input either parses into a valid specification (which
// prints back) or throws InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rampart/common/error.hpp"
#include "rampart/synth/parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const rampart::synth::Specification spec =
        rampart::synth::ParseStructuredSlugs(text, "fuzz.structuredslugs");
    spec.Validate();
    for (int s = 0; s < rampart::synth::kNumSections; ++s) {
      for (const auto& p : spec.section(static_cast<rampart::synth::Section>(s))) {
        (void)rampart::synth::ToString(p.formula, spec);
      }
    }
  } catch (const rampart::InputError&) {
  }
  return 0;
}
