# Experiment II with the robot set at an angle on the left table (tests/integration): its first drive
# toward the zone meets the table's edge about 30 deg off square and stops there. The footprint it
# marks as its own ground (a 0.10 m disc about its pose) may reach past an edge met so, beside the
# strip the felt drop forgets; with this seed's sensor noise the map then holds a cell level with
# both tables at the gap feature's origin, and the gap measures 0 m along every axis on it. No
# injected faults. Otherwise data/scenarios/experiment2.yaml.
name: experiment2-oblique-edge
seed: 2
task: ../../../data/tasks/experiment2.task
time_limit_s: 1800
world:
  floor_color: [170, 170, 165]
  objects:
    - {type: table, name: left_table, center: [-0.5, 0.0], size: [1.0, 0.8, 0.74]}
    - {type: table, name: right_table, center: [0.66, 0.0], size: [1.0, 0.8, 0.74]}
    - {type: wedge, name: wedge_a, center: [-0.30, 0.28], yaw_deg: 0, tag: 1}
    - {type: wedge, name: wedge_b, center: [-0.30, -0.28], yaw_deg: 180, tag: 2}
    - {type: block, name: block_a, center: [-0.12, 0.28], tag: 3}
    - {type: goal_zone, name: goal, color: pink, center: [0.40, -0.25], size: [0.25, 0.25]}
    - {type: wall, name: back_wall, center: [0.1, 1.5], size: [4.0, 0.05, 1.2]}
robot:
  pose: [-0.45, 0.30, -30]
  configuration: Car
  modules: 3
materials: [wedge_a, wedge_b, block_a]
sensors:
  front: {width: 320, height: 240}
faults: []
# The task's propositions (data/tasks/experiment2.task) bound to what the robot perceives and does
# (rampart/planner/bindings.hpp).
bindings:
  sensors:
    goal_seen: {seen: pink zone}        # a pink zone in the robot's belief
    in_goal_zone: {inside: pink zone}   # the robot inside its perceived extent
  actions:
    explore: {explore: pink zone}       # look around, explore until it is seen
    go_to_goal: {go_to: pink zone}      # drive into it; build when the way is not driveable
