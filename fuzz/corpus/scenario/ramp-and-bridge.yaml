# Beyond the paper: a task that needs both structures. The pink goal zone lies on platform B, 16 cm
# up and 16 cm beyond platform A, which is itself 16 cm above the floor the robot starts on. The
# robot carries the ramp (fetched assembled, as in Experiment I) to platform A's edge and climbs it,
# then builds the paper's bridge from the two wedges and the block lying on platform A, crosses to
# platform B and reaches the zone. Units: metres, degrees.
name: ramp-and-bridge
seed: 2018
task: t.task
time_limit_s: 3000
world:
  floor_color: [150, 150, 160]
  objects:
    - {type: box, name: platform_a, center: [1.30, 0.0], size: [0.8, 0.9, 0.16], color: [120, 110, 100]}
    - {type: box, name: platform_b, center: [2.26, 0.0], size: [0.8, 0.9, 0.16], color: [120, 110, 100]}
    - {type: goal_zone, name: goal, color: pink, center: [2.27, 0.0], size: [0.25, 0.25]}
    # the ramp, assembled: a wedge, and a wedge on a block
    - {type: wedge, name: ramp_low, center: [0.30, -0.45], yaw_deg: 0, tag: 11}
    - {type: block, name: ramp_block, center: [0.38, -0.45], tag: 12}
    - {type: wedge, name: ramp_high, center: [0.38, -0.45], yaw_deg: 0, tag: 13}
    # the bridge's pieces, on platform A
    - {type: wedge, name: wedge_a, center: [1.35, 0.30], yaw_deg: 0, tag: 1}
    - {type: wedge, name: wedge_b, center: [1.35, -0.30], yaw_deg: 180, tag: 2}
    - {type: block, name: block_a, center: [1.53, 0.30], tag: 3}
    - {type: wall, name: back_wall, center: [3.0, 0.0], size: [0.05, 4.0, 1.2]}
robot:
  pose: [0.1, 0.0, 0]
  configuration: Car
  modules: 3
materials: [ramp_low, ramp_block, ramp_high, wedge_a, wedge_b, block_a]
sensors:
  # the front camera raised as in Experiment I, so that the platforms' tops are seen
  front: {width: 320, height: 240, mount_height: 0.30}
faults: []
bindings:
  sensors:
    goal_seen: {seen: pink zone}
    in_goal_zone: {inside: pink zone}
  actions:
    explore: {explore: pink zone}
    go_to_goal: {go_to: pink zone}
