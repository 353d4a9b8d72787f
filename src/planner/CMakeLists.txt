# The high-level planner (paper §III-C): the robot's belief, navigation, the task controller's
# executor, action resolution against the design library, structure choice and assembly.
rampart_add_library(planner
  SOURCES
    belief.cpp
    navigation.cpp
    bindings.cpp
    executor.cpp
    recovery.cpp
    recovery_policies.cpp
    resolve.cpp
    perceive.cpp
    augmentation.cpp
    gap_edges.cpp
    gap_sight.cpp
    gap_camera.cpp
    assembly_plan.cpp
    assembly_pieces.cpp
    assembly_joints.cpp
    assembly.cpp
    crossing.cpp
    drawers.cpp
    ramp_at_ledge.cpp
    skills/explore.cpp
    skills/go_to.cpp
    skills/open_drawer.cpp
    skills/climb_onto.cpp
    skills/inspect.cpp
  PUBLIC_DEPS rampart::planner_interfaces rampart::perception rampart::characterize rampart::synth
    rampart::task rampart::library rampart::terrain rampart::map)
