# A generated world (rampart scenario generate gap --seed 1; docs/generated-worlds.md):
# a 0.111 m gap between two 0.229 m surfaces; 2 wedges and 4 blocks on the robot's.
name: gap-1
seed: 1
task: t.task
time_limit_s: 1800
expect: complete
expect_reason: "a bridge of two wedges and 0 blocks (160 mm) rests at least 20 mm on each side of the 0.111 m gap"
world:
  floor_color: [150, 150, 160]
  objects:
    - {type: table, name: near_table, center: [-1.074, 0.048], size: [1.290, 1.020, 0.229], yaw_deg: 5.8}
    - {type: table, name: far_table, center: [0.144, 0.172], size: [0.936, 0.831, 0.229], yaw_deg: 5.8}
    - {type: wedge, name: wedge_1, center: [-1.519, -0.287], yaw_deg: -78.9, tag: 1}
    - {type: wedge, name: wedge_2, center: [-1.548, 0.005], yaw_deg: -30.5, tag: 2}
    - {type: block, name: block_3, center: [-0.517, -0.232], yaw_deg: -38.0, tag: 3}
    - {type: block, name: block_4, center: [-1.317, -0.353], yaw_deg: 41.8, tag: 4}
    - {type: block, name: block_5, center: [-1.646, 0.214], yaw_deg: -75.6, tag: 5}
    - {type: block, name: block_6, center: [-1.112, -0.039], yaw_deg: -176.7, tag: 6}
    - {type: goal_zone, name: goal, color: pink, center: [-0.073, 0.176], size: [0.250, 0.250], yaw_deg: -144.0}
robot: {pose: [-1.074, -0.307, 178.0], configuration: Car, modules: 3}
materials: [wedge_1, wedge_2, block_3, block_4, block_5, block_6]
sensors:
  front: {width: 320, height: 240}
faults:
  - {kind: perception.missed_detection, probability: 0.01}
  - {kind: perception.false_detection, probability: 0.004}
  - {kind: perception.feature_pose_error, probability: 0.003}
  - {kind: navigation.drift, probability: 0.003}
  - {kind: hardware.lost_command, probability: 0.009}
  - {kind: hardware.encoder_miscalibration, probability: 0.15}
  - {kind: setup.misplaced_object, probability: 0.4, magnitude: 2.0, on_its_surface: true}
  - {kind: perception.camera_miscalibration, probability: 0.45, magnitude: 2.0}
bindings:
  sensors:
    goal_seen: {seen: pink zone}
    in_goal_zone: {inside: pink zone}
  actions:
    explore: {explore: pink zone}
    go_to_goal: {go_to: pink zone}
