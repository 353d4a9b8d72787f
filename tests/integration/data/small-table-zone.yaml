# The goal zone 0.7 m ahead of the robot on the 1.3 m x 0.9 m table it stands on: nearer than the
# front camera's 0.6 m minimum range in part, so the first sighting has no extent; no stance 1 m
# from the zone lies on the table (tests/integration/scenarios_test.cpp). No injected faults.
# Units: metres, degrees.
name: small-table-zone
seed: 2018
task: ../../../data/tasks/experiment2.task
time_limit_s: 600
expect: complete
expect_reason: "the goal zone lies on the table the robot stands on: nothing to build"
world:
  floor_color: [150, 150, 160]
  objects:
    - {type: table, name: table, center: [0.0, 0.0], size: [1.3, 0.9, 0.42]}
    - {type: goal_zone, name: goal, color: pink, center: [0.30, 0.0], size: [0.25, 0.25]}
robot: {pose: [-0.40, 0.0, 0.0], configuration: Car, modules: 3}
materials: []
sensors:
  front: {width: 320, height: 240}
faults: []
bindings:
  sensors:
    goal_seen: {seen: pink zone}
    in_goal_zone: {inside: pink zone}
  actions:
    explore: {explore: pink zone}
    go_to_goal: {go_to: pink zone}
