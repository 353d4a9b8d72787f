// Fuzzes the native map YAML sidecar: the image it names is a fixed valid 2 x 2 PNG.
#include <filesystem>

#include "fuzz_support.hpp"
#include "rampart/common/error.hpp"
#include "rampart/map/io.hpp"
#include "rampart/map/png.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool init = [] {
    rampart::map::Gray16Image img;
    img.width = img.height = 2;
    img.pixels = {1, 2, 3, 0};
    const char* shm = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
    rampart::map::WritePngGray16(std::string(shm) + "/img.png", img);
    return true;
  }();
  (void)init;
  rampart::fuzz::ScratchFile file(data, size, "yaml");
  try {
    rampart::map::ReadNativeMap(file.path());
  } catch (const rampart::InputError&) {
  }
  return 0;
}
