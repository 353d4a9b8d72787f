# A generated world (rampart scenario generate gap --seed 2; docs/generated-worlds.md):
# a 0.068 m gap between two 0.920 m surfaces; 3 wedges and 5 blocks on the robot's.
name: gap-2
seed: 2
task: t.task
time_limit_s: 1800
expect: complete
expect_reason: "a bridge of two wedges and 0 blocks (160 mm) rests at least 20 mm on each side of the 0.068 m gap"
world:
  floor_color: [150, 150, 160]
  objects:
    - {type: table, name: near_table, center: [-0.619, 0.142], size: [1.017, 1.143, 0.920], yaw_deg: -12.0}
    - {type: table, name: far_table, center: [0.405, -0.076], size: [0.940, 0.628, 0.920], yaw_deg: -12.0}
    - {type: wedge, name: wedge_1, center: [-0.716, -0.210], yaw_deg: 52.7, tag: 1}
    - {type: wedge, name: wedge_2, center: [-0.985, -0.236], yaw_deg: 150.2, tag: 2}
    - {type: wedge, name: wedge_3, center: [-0.278, 0.548], yaw_deg: 3.2, tag: 3}
    - {type: block, name: block_4, center: [-0.711, 0.006], yaw_deg: -152.5, tag: 4}
    - {type: block, name: block_5, center: [-0.537, 0.554], yaw_deg: 36.0, tag: 5}
    - {type: block, name: block_6, center: [-0.421, -0.201], yaw_deg: 55.5, tag: 6}
    - {type: block, name: block_7, center: [-0.540, -0.360], yaw_deg: -64.5, tag: 7}
    - {type: block, name: block_8, center: [-0.906, -0.001], yaw_deg: -68.2, tag: 8}
    - {type: goal_zone, name: goal, color: pink, center: [0.402, -0.148], size: [0.250, 0.250], yaw_deg: 66.2}
    - {type: box, name: box_1, center: [1.502, 0.756], size: [0.336, 0.268, 0.611], yaw_deg: -159.0, color: [200, 200, 60]}
    - {type: box, name: box_2, center: [0.375, -1.946], size: [0.359, 0.243, 0.405], yaw_deg: -130.7, color: [120, 110, 100]}
robot: {pose: [-0.540, 0.183, -166.3], configuration: Car, modules: 3}
materials: [wedge_1, wedge_2, wedge_3, block_4, block_5, block_6, block_7, block_8]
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
