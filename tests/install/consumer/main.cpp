// Reads a map with the installed rampart and prints its size.
#include <cstdio>

#include "rampart/common/error.hpp"
#include "rampart/config.hpp"
#include "rampart/map/convert.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  try {
    const rampart::map::ElevationMap m = rampart::map::LoadMap(argv[1]);
    std::printf("consumer: map %d x %d at %g m (rampart %s)\n", m.size_x(), m.size_y(),
                m.resolution(), RAMPART_VERSION);
  } catch (const rampart::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
