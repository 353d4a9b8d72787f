# A desk whose drawers' label sits 7 cm from the desk's side edge (the generated world of
# `rampart scenario generate drawer --seed 2`, docs/generated-worlds.md, its task named relative
# to this file): the arm grips a front straight ahead, so a robot that approaches the label a few
# centimetres to that side misses the desk. The lowest drawer is empty, so once it is open the
# answer is "cannot" (tests/integration/scenarios_test.cpp). Units: metres, degrees.
name: drawer-label-near-side
seed: 2
task: ../../../data/tasks/experiment1.task
time_limit_s: 2400
expect: cannot
expect_reason: "the lowest drawer is empty: no ledge of contents to climb onto"
world:
  floor_color: [150, 150, 160]
  objects:
    - {type: desk, name: drawers, center: [-0.041, -0.272], size: [0.569, 0.583, 0.870], yaw_deg: 89.6, drawers: [{bottom: 0.019, height: 0.101, contents: 0.000}, {bottom: 0.153, height: 0.148, contents: 0.115}, {bottom: 0.323, height: 0.086, contents: 0.057}]}
    - {type: label, name: drawer_label, color: pink, center: [0.181, 0.011, 0.788], size: [0.100, 0.060], facing_deg: 89.6}
    - {type: wedge, name: wedge_1, center: [0.832, 1.616], yaw_deg: -109.7, tag: 1}
    - {type: block, name: block_2, center: [0.805, 1.540], yaw_deg: -109.7, tag: 2}
    - {type: wedge, name: wedge_3, center: [0.805, 1.540], yaw_deg: -109.7, tag: 3}
    - {type: wedge, name: wedge_4, center: [0.755, 0.416], yaw_deg: -30.2, tag: 4}
    - {type: wedge, name: wedge_5, center: [-0.017, 1.801], yaw_deg: -123.6, tag: 5}
    - {type: wedge, name: wedge_6, center: [0.039, 1.621], yaw_deg: -167.5, tag: 6}
    - {type: wedge, name: wedge_7, center: [0.535, 2.025], yaw_deg: -47.2, tag: 7}
    - {type: wedge, name: wedge_8, center: [-0.229, 1.193], yaw_deg: -56.3, tag: 8}
    - {type: block, name: block_9, center: [0.853, 1.294], yaw_deg: -10.2, tag: 9}
    - {type: block, name: block_10, center: [-0.142, 1.897], yaw_deg: 49.4, tag: 10}
    - {type: block, name: block_11, center: [1.051, 1.958], yaw_deg: -154.1, tag: 11}
    - {type: block, name: block_12, center: [-0.629, 1.165], yaw_deg: -157.4, tag: 12}
    - {type: block, name: block_13, center: [0.834, 0.676], yaw_deg: -71.4, tag: 13}
    - {type: block, name: block_14, center: [-0.664, 1.828], yaw_deg: -46.4, tag: 14}
robot: {pose: [0.168, 1.259, -146.7], configuration: Car, modules: 3}
materials: [wedge_1, block_2, wedge_3, wedge_4, wedge_5, wedge_6, wedge_7, wedge_8, block_9, block_10, block_11, block_12, block_13, block_14]
sensors:
  front: {width: 320, height: 240, mount_height: 0.30}
faults:
  - {kind: perception.missed_detection, probability: 0.01}
  - {kind: perception.false_detection, probability: 0.004}
  - {kind: perception.feature_pose_error, probability: 0.003}
  - {kind: navigation.drift, probability: 0.006}
  - {kind: hardware.lost_command, probability: 0.018}
  - {kind: hardware.encoder_miscalibration, probability: 0.2}
  - {kind: setup.misplaced_object, probability: 0.05, magnitude: 2.0, on_its_surface: true}
  - {kind: perception.camera_miscalibration, probability: 0.45, magnitude: 2.0}
bindings:
  sensors:
    pink_drawer: {seen: pink label}
    drawer_open: {done: open_drawer}
    on_drawer: {done: climb_drawer}
    second_drawer_open: {done: open_second_drawer}
  actions:
    explore: {explore: pink label}
    open_drawer: {open_drawer: 1}
    climb_drawer: {climb_onto: drawer 1}
    open_second_drawer: {open_drawer: 2}
    inspect: {inspect: drawer 2}
# The wheels slip 5 deg counter-clockwise, unseen by odometry, on the last turn of the first look
# around (its 16th turn in place), after the label was mapped: the estimate's heading is off
# toward the desk's near side edge from then on.
script:
  - {kind: wheel_slip, turn: 16, move: [0, 0, 5]}
