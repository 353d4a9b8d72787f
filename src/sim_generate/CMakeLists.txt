# Generated worlds with known answers (rampart/sim/generate.hpp, docs/generated-worlds.md): beside
# sim, because the answers use the structure library's limits (library), which sim does not.
rampart_add_library(sim_generate
  SOURCES generate.cpp
  PUBLIC_DEPS rampart::sim
  PRIVATE_DEPS rampart::library)
