# Two platforms 0.296 m high, A on the floor and B beyond a 0.245 m gap walled on its other three
# sides, the pink zone on B (a two-structures world, docs/generated-worlds.md), the robot (3 modules,
# front camera 0.30 m up) on the floor 1.2 m before A (tests/integration/scripted_test.cpp,
# HiddenZone): from the floor the camera looks along the platforms' tops and never sees the zone.
# No injected faults.
name: zone-hidden-0296
seed: 6
task: ../../../data/tasks/experiment2.task
time_limit_s: 3000
expect: cannot
expect_reason: "the 0.296 m ledge is too high to drive onto, no configuration of 3 modules climbs a ledge and no ramp's top (a multiple of 0.08 m) ends within the step climbRamp takes (0.015 m up, 0.020 m down) of it"
world:
  floor_color: [150, 150, 160]
  objects:
    - {type: box, name: platform_a, center: [-0.163, 0.350], size: [0.782, 0.942, 0.296], yaw_deg: -177.7, color: [120, 110, 100]}
    - {type: box, name: platform_b, center: [-1.106, 0.311], size: [0.616, 0.942, 0.296], yaw_deg: -177.7, color: [120, 110, 100]}
    - {type: wall, name: wall_left, center: [-0.991, -0.183], size: [0.916, 0.050, 0.600], yaw_deg: -177.7}
    - {type: wall, name: wall_right, center: [-1.032, 0.814], size: [0.916, 0.050, 0.600], yaw_deg: -177.7}
    - {type: wall, name: wall_back, center: [-1.442, 0.298], size: [0.050, 0.948, 0.600], yaw_deg: -177.7}
    - {type: wedge, name: wedge_1, center: [1.146, -0.068], yaw_deg: 42.8, tag: 1}
    - {type: wedge, name: wedge_2, center: [1.606, -0.031], yaw_deg: 57.2, tag: 2}
    - {type: wedge, name: wedge_3, center: [1.454, -0.109], yaw_deg: 73.8, tag: 3}
    - {type: wedge, name: wedge_4, center: [-0.255, 0.477], yaw_deg: 73.4, tag: 4}
    - {type: wedge, name: wedge_5, center: [-0.361, 0.229], yaw_deg: 93.2, tag: 5}
    - {type: wedge, name: wedge_6, center: [-0.262, -0.026], yaw_deg: 79.2, tag: 6}
    - {type: block, name: block_7, center: [-0.392, 0.657], yaw_deg: -97.2, tag: 7}
    - {type: goal_zone, name: goal, color: pink, center: [-1.016, 0.473], size: [0.250, 0.250], yaw_deg: 146.9}
robot: {pose: [1.029, 0.680, 177.9], configuration: Car, modules: 3}
materials: [wedge_1, wedge_2, wedge_3, wedge_4, wedge_5, wedge_6, block_7]
sensors:
  front: {width: 320, height: 240, mount_height: 0.30}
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
