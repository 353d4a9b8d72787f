# FindBuDDy: the BuDDy BDD package (Debian's libbdd-dev ships no CMake config).
#
# Defines the imported target BuDDy::BuDDy (library and include directory) and BuDDy_FOUND,
# BuDDy_INCLUDE_DIR, BuDDy_LIBRARY. Installed beside rampartConfig.cmake so that a consumer of the
# package finds BuDDy the same way rampart's own build does: exported targets name BuDDy::BuDDy,
# never a path.
find_path(BuDDy_INCLUDE_DIR NAMES bdd.h)
find_library(BuDDy_LIBRARY NAMES bdd)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(BuDDy REQUIRED_VARS BuDDy_LIBRARY BuDDy_INCLUDE_DIR)
mark_as_advanced(BuDDy_INCLUDE_DIR BuDDy_LIBRARY)

if(BuDDy_FOUND AND NOT TARGET BuDDy::BuDDy)
  add_library(BuDDy::BuDDy UNKNOWN IMPORTED)
  set_target_properties(BuDDy::BuDDy PROPERTIES
    IMPORTED_LOCATION "${BuDDy_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${BuDDy_INCLUDE_DIR}")
endif()
