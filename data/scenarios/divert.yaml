# Beyond the paper: sensing while a skill runs (docs/planner.md, "Sensing during skills"). The
# robot's task (data/tasks/divert.task) is the pink zone unless a green zone is seen. Only the pink
# zone is there at the start; the green one appears 5 s into the robot's first drive, on its way to
# the pink zone (world_events: docs/simulation.md, "World events"). The robot sees it from the
# pink zone's viewpoint, its go_pink is preempted, and the controller sends it to the green zone.
# Units: metres, degrees.
name: divert
seed: 2018
task: ../tasks/divert.task
time_limit_s: 1800
world:
  floor_color: [170, 170, 165]
  objects:
    - {type: table, name: table, center: [0.0, 0.0], size: [2.4, 0.8, 0.74]}
    - {type: goal_zone, name: pink_zone, color: pink, center: [0.70, 0.17], size: [0.25, 0.25]}
    - {type: goal_zone, name: green_zone, color: green, center: [0.80, -0.17], size: [0.25, 0.25]}
    - {type: wall, name: back_wall, center: [0.1, 1.5], size: [4.0, 0.05, 1.2]}
robot:
  pose: [-0.95, 0.0, 0]
  configuration: Car
  modules: 3
materials: []
sensors:
  front: {width: 320, height: 240}
faults: []
world_events:
  - {kind: appear, object: green_zone, drive: 1, after_s: 5}
# The task's propositions bound to what the robot perceives and does (rampart/planner/bindings.hpp).
bindings:
  sensors:
    pink_seen: {seen: pink zone}
    green_seen: {seen: green zone}
    in_pink: {inside: pink zone}
    in_green: {inside: green zone}
  actions:
    explore: {explore: pink zone}
    go_pink: {go_to: pink zone}
    go_green: {go_to: green zone}
