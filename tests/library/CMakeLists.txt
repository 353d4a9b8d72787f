rampart_add_test(library_tests
  SOURCES design_library_test.cpp structure_test.cpp generated_template_test.cpp limits_test.cpp
  DEPS rampart::library
  LABELS library)

# the CLI: rampart library check, rampart structures list|design
rampart_add_test(cli_library_tests
  SOURCES library_cli_test.cpp
  DEPS rampart::library
  LABELS library cli)
add_dependencies(cli_library_tests rampart_cli)
