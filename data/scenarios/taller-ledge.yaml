# Beyond the paper: the pink goal zone lies on a platform 24 cm high, a ledge taller than
# Experiment I's 16 cm. The robot finds the ledge, measures it, and builds the 240 mm ramp (three
# wedges on stacks of 0, 1 and 2 blocks; DesignRamp's, the library's ramp-240) from the six pieces
# lying apart on the floor, carries it to the ledge and climbs it. Units: metres, degrees.
name: taller-ledge
seed: 2018
task: ../tasks/experiment2.task
time_limit_s: 2400
world:
  floor_color: [150, 150, 160]
  objects:
    - {type: box, name: platform, center: [1.45, 0.0], size: [0.7, 0.9, 0.24], color: [120, 110, 100]}
    - {type: goal_zone, name: goal, color: pink, center: [1.55, 0.0], size: [0.25, 0.25]}
    - {type: wedge, name: wedge_a, center: [-0.10, -0.35], yaw_deg: 0, tag: 21}
    - {type: wedge, name: wedge_b, center: [0.02, -0.35], yaw_deg: 0, tag: 22}
    - {type: wedge, name: wedge_c, center: [0.14, -0.35], yaw_deg: 0, tag: 23}
    - {type: block, name: block_a, center: [0.26, -0.35], tag: 24}
    - {type: block, name: block_b, center: [0.38, -0.35], tag: 25}
    - {type: block, name: block_c, center: [0.50, -0.35], tag: 26}
    - {type: wall, name: back_wall, center: [2.2, 0.0], size: [0.05, 4.0, 1.2]}
robot:
  pose: [0.2, 0.0, 0]
  configuration: Car
  modules: 3
materials: [wedge_a, wedge_b, wedge_c, block_a, block_b, block_c]
sensors:
  # the front camera raised as in Experiment I, so that the platform's top is seen
  front: {width: 320, height: 240, mount_height: 0.30}
faults: []
# The task's propositions (data/tasks/experiment2.task) bound to what the robot perceives and does.
bindings:
  sensors:
    goal_seen: {seen: pink zone}
    in_goal_zone: {inside: pink zone}
  actions:
    explore: {explore: pink zone}
    go_to_goal: {go_to: pink zone}
