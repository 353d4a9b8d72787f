# GR(1) synthesis on BuDDy. Debian's libbdd-dev ships no CMake config (PLATFORM.md): find it by hand.
find_library(RAMPART_BDD_LIBRARY NAMES bdd REQUIRED)
find_path(RAMPART_BDD_INCLUDE_DIR bdd.h REQUIRED)

rampart_add_library(synth
  SOURCES spec.cpp parse.cpp strategy.cpp bdd_internal.cpp synthesis.cpp check.cpp export.cpp
  PUBLIC_DEPS rampart::common
  PRIVATE_DEPS ${RAMPART_BDD_LIBRARY})
target_include_directories(rampart_synth SYSTEM PRIVATE ${RAMPART_BDD_INCLUDE_DIR})
