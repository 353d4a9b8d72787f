# GR(1) synthesis on BuDDy (BuDDy::BuDDy: cmake/FindBuDDy.cmake, found in the top-level CMakeLists.txt).
rampart_add_library(synth
  SOURCES spec.cpp parse.cpp strategy.cpp bdd_internal.cpp synthesis.cpp check.cpp export.cpp
  PUBLIC_DEPS rampart::common
  PRIVATE_DEPS BuDDy::BuDDy)
