# Beyond the paper: the goal is on the robot's own table, so it drives there and builds nothing.
# Units: metres, degrees.
name: no-build
seed: 2018
task: t.task
time_limit_s: 1800
world:
  floor_color: [170, 170, 165]
  objects:
    - {type: table, name: table, center: [0.0, 0.0], size: [2.0, 0.8, 0.74]}
    - {type: wedge, name: wedge_a, center: [-0.30, 0.28], yaw_deg: 0, tag: 1}
    - {type: block, name: block_a, center: [-0.12, 0.28], tag: 3}
    - {type: goal_zone, name: goal, color: pink, center: [0.65, 0.0], size: [0.25, 0.25]}
    - {type: wall, name: back_wall, center: [0.1, 1.5], size: [4.0, 0.05, 1.2]}
robot:
  pose: [-0.62, 0.0, 0]
  configuration: Car
  modules: 3
materials: [wedge_a, block_a]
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
