cmake_minimum_required(VERSION 3.25)

# C is enabled because PCL's CMake config loads VTK's, which needs MPI::MPI_C (see docs/BUILDING.md).
project(rampart VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Environment augmentation for modular robots (Tosun et al., ICRA 2018)")

option(RAMPART_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RAMPART_BUILD_BENCHMARKS "Build the Google Benchmark programs under bench/" ON)
option(RAMPART_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(RAMPART_WITH_PCL "Build the PCL point-cloud adapter (rampart::map_pcl)" ON)
option(RAMPART_WITH_OCTOMAP "Build the OctoMap adapter (rampart::map_octomap)" ON)
option(RAMPART_BUILD_PYTHON "Build the Python package rampart when pybind11 and numpy are found" ON)
option(RAMPART_WITH_MPI "rampart batch over MPI ranks when an MPI is found (docs/batch.md)" ON)
option(RAMPART_BUILD_EXAMPLES "Build the example programs under examples/ (docs/examples.md)" ON)
set(RAMPART_TEST_TIMEOUT_SCALE 1 CACHE STRING
    "Factor on the tests' own TIMEOUT properties (the asan preset raises it; see rampart_test_timeout)")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(RampartHelpers)

set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(apriltag REQUIRED)  # perception, sim (Debian's libapriltag-dev)
# synth: Debian's libbdd-dev ships no CMake config; cmake/FindBuDDy.cmake makes BuDDy::BuDDy
find_package(BuDDy REQUIRED)

if(RAMPART_WITH_PCL)
  # PCL -> VTK -> MPI::MPI_C: find MPI first or the generate step fails (PLATFORM.md).
  find_package(MPI COMPONENTS C)
  find_package(PCL 1.12 REQUIRED COMPONENTS common io sample_consensus segmentation)
endif()
if(RAMPART_WITH_OCTOMAP)
  find_package(octomap REQUIRED)
endif()
if(RAMPART_WITH_MPI)
  find_package(MPI COMPONENTS C)  # optional: found -> `rampart batch` splits seeds over ranks
endif()

configure_file(cmake/config.hpp.in "${CMAKE_BINARY_DIR}/include/rampart/config.hpp" @ONLY)

if(RAMPART_BUILD_FUZZERS)
  # coverage feedback for libFuzzer in every library, sanitizers everywhere (the fuzz preset only)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(apps/rampart)
if(RAMPART_BUILD_PYTHON)
  add_subdirectory(python)  # docs/python.md
endif()
add_subdirectory(web)  # the mission viewer (npm + Vite), docs/viewer.md
if(RAMPART_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(RAMPART_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(RAMPART_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(RAMPART_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# --- installable package: find_package(rampart) -------------------------------------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY include/rampart DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES "${CMAKE_BINARY_DIR}/include/rampart/config.hpp"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rampart)
install(EXPORT rampartTargets NAMESPACE rampart::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rampart)
set(RAMPART_INSTALL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/rampart")  # rampart_DATA_DIR of the package
configure_package_config_file(cmake/rampartConfig.cmake.in
  "${CMAKE_BINARY_DIR}/rampartConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rampart
  PATH_VARS RAMPART_INSTALL_DATA_DIR)
# the real office scan the examples read by default (data/real/README.md: its source and licence)
install(FILES data/real/freiburg1_360.bt data/real/README.md DESTINATION ${RAMPART_INSTALL_DATA_DIR}/real)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/rampartConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/rampartConfig.cmake" "${CMAKE_BINARY_DIR}/rampartConfigVersion.cmake"
              cmake/FindBuDDy.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rampart)
