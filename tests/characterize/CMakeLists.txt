rampart_add_test(characterize_tests
  SOURCES search_test.cpp template_test.cpp refine_test.cpp scenes.cpp
  DEPS rampart::characterize
  LABELS characterize)

# the real office OctoMap (needs the OctoMap adapter)
if(RAMPART_WITH_OCTOMAP)
  rampart_add_test(characterize_real_tests
    SOURCES real_map_test.cpp
    DEPS rampart::characterize rampart::map_convert
    LABELS characterize)
endif()

# the tool itself
rampart_add_test(characterize_cli_tests
  SOURCES cli_test.cpp scenes.cpp
  DEPS rampart::map nlohmann_json::nlohmann_json
  LABELS characterize cli)
add_dependencies(characterize_cli_tests rampart_cli)
