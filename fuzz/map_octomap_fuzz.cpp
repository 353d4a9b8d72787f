// Fuzzes the OctoMap .bt reader (OcTree::readBinary, then the rasterisation).
#include "fuzz_support.hpp"
#include "rampart/common/error.hpp"
#include "rampart/map/octomap_adapter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rampart::fuzz::ScratchFile file(data, size, "bt");
  try {
    rampart::map::ReadOctoMap(file.path());
  } catch (const rampart::InputError&) {
  }
  return 0;
}
