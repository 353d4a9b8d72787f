# The world of the paper's Experiment II (§V-B): two tables 16 cm apart, the robot on the left one with
# two wedges and a block, a pink goal zone on the right table. Units: metres, degrees.
name: experiment2
seed: 2018
task: ../tasks/experiment2.task
time_limit_s: 1800
world:
  floor_color: [170, 170, 165]
  objects:
    - {type: table, name: left_table, center: [-0.5, 0.0], size: [1.0, 0.8, 0.74]}
    - {type: table, name: right_table, center: [0.66, 0.0], size: [1.0, 0.8, 0.74]}
    - {type: wedge, name: wedge_a, center: [-0.30, 0.28], yaw_deg: 0, tag: 1}
    - {type: wedge, name: wedge_b, center: [-0.30, -0.28], yaw_deg: 180, tag: 2}
    - {type: block, name: block_a, center: [-0.12, 0.28], tag: 3}
    - {type: goal_zone, name: goal, color: pink, center: [0.75, 0.0], size: [0.25, 0.25]}
    - {type: wall, name: back_wall, center: [0.1, 1.5], size: [4.0, 0.05, 1.2]}
robot:
  pose: [-0.62, 0.0, 0]
  configuration: Car
  modules: 3
materials: [wedge_a, wedge_b, block_a]
sensors:
  front: {width: 320, height: 240}
# Default noise and fault rates, calibrated by recovery-off batches against the paper's
# Table I (docs/RESULTS.md, "Calibration"): per frame for perception, per behaviour for
# drift and lost commands, per run for encoder and camera mis-calibration and set-up errors.
# A set-up error is an experimenter's misplacement: the piece stays on the surface it was set on.
faults:
  - {kind: perception.missed_detection, probability: 0.01}
  - {kind: perception.false_detection, probability: 0.004}
  - {kind: perception.feature_pose_error, probability: 0.003}
  - {kind: navigation.drift, probability: 0.003}
  - {kind: hardware.lost_command, probability: 0.009}
  - {kind: hardware.encoder_miscalibration, probability: 0.15}
  - {kind: setup.misplaced_object, probability: 0.4, magnitude: 2.0, on_its_surface: true}
  - {kind: perception.camera_miscalibration, probability: 0.45, magnitude: 2.0}
# The task's propositions (data/tasks/experiment2.task) bound to what the robot perceives and does
# (rampart/planner/bindings.hpp).
bindings:
  sensors:
    goal_seen: {seen: pink zone}        # a pink zone in the robot's belief
    in_goal_zone: {inside: pink zone}   # the robot inside its perceived extent
  actions:
    explore: {explore: pink zone}       # look around, explore until it is seen
    go_to_goal: {go_to: pink zone}      # drive into it; build when the way is not driveable
