// Fuzzes the PCD reader (PCL adapter).
#include "fuzz_support.hpp"
#include "rampart/common/error.hpp"
#include "rampart/map/pcl_adapter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rampart::fuzz::ScratchFile file(data, size, "pcd");
  try {
    rampart::map::ReadPointCloud(file.path());
  } catch (const rampart::InputError&) {
  }
  return 0;
}
