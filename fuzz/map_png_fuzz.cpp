// Fuzzes the 16-bit PNG reader behind native maps: any bytes give a map image or an InputError.
#include "fuzz_support.hpp"
#include "rampart/common/error.hpp"
#include "rampart/map/png.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rampart::fuzz::ScratchFile file(data, size, "png");
  try {
    const auto img = rampart::map::ReadPngGray16(file.path());
    if (img.pixels.size() != static_cast<std::size_t>(img.width) * img.height) __builtin_trap();
  } catch (const rampart::InputError&) {
  }
  return 0;
}
