// Fuzzes the .slugsin reader: any input either parses into a valid specification or throws
// InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rampart/common/error.hpp"
#include "rampart/synth/parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const rampart::synth::Specification spec = rampart::synth::ParseSlugsin(text, "fuzz.slugsin");
    spec.Validate();
  } catch (const rampart::InputError&) {
  }
  return 0;
}
