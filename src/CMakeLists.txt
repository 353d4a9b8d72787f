# One folder per module; arrows of docs/ARCHITECTURE.md (and DESIGN.md) say which may use which.
add_subdirectory(common)
add_subdirectory(map)
add_subdirectory(planner_interfaces)
add_subdirectory(terrain)
add_subdirectory(characterize)
add_subdirectory(synth)
add_subdirectory(viz)
add_subdirectory(sim)
