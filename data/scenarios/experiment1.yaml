# The world of the paper's Experiment I (§V-A): metal office drawers marked with a pink label; the
# lowest drawer holds contents up to 16 cm, a ledge no configuration can climb; a ramp (two wedges and a
# block, assembled) stands on the floor nearby. Units: metres, degrees.
name: experiment1
seed: 2018
task: ../tasks/experiment1.task
time_limit_s: 2400
world:
  floor_color: [150, 150, 160]
  objects:
    - type: desk
      name: drawers
      center: [2.0, 0.0]
      size: [0.5, 0.45, 0.72]
      yaw_deg: 180
      drawers:
        # the lowest drawer runs on the floor (no gap under it: through a gap the robot's camera
        # would see the floor under the open drawer and its map would lose the drawer's top)
        - {bottom: 0.0, height: 0.16, contents: 0.16}
        - {bottom: 0.20, height: 0.14, contents: 0.05}
        - {bottom: 0.36, height: 0.14}
        - {bottom: 0.52, height: 0.16}
    - {type: label, name: drawer_label, color: pink, center: [1.73, 0.0, 0.43], size: [0.10, 0.06], facing_deg: 180}
    # the ramp, assembled (as in the paper): a wedge, and a wedge on a block
    - {type: wedge, name: ramp_low, center: [0.9, -0.8], yaw_deg: 0, tag: 11}
    - {type: block, name: ramp_block, center: [0.98, -0.8], tag: 12}
    - {type: wedge, name: ramp_high, center: [0.98, -0.8], yaw_deg: 0, tag: 13}
    - {type: wall, name: back_wall, center: [2.5, 0.0], size: [0.05, 4.0, 1.2]}
    - {type: box, name: bin, center: [1.6, 1.0], size: [0.3, 0.3, 0.35], color: [60, 90, 140]}
robot:
  pose: [0.6, 0.0, 0]
  configuration: Car
  modules: 3
materials: [ramp_low, ramp_block, ramp_high]
sensors:
  # the front camera raised on a stem so that the top of the drawer's contents is seen (from the
  # default 5 cm a ledge's top is never in view), level
  front: {width: 320, height: 240, mount_height: 0.30}
# Fault rates calibrated by recovery-off batches against the paper's Table I
# (docs/RESULTS.md, "Calibration"): per frame for perception, per behaviour for drift and
# lost commands, per run for encoder and camera mis-calibration and set-up errors. The same
# per-frame perception rates and camera mis-calibration as Experiment II; lost commands (2.7 times), encoder
# errors and wheel slip higher (the paper's Experiment I had more hardware and navigation failures);
# set-up errors rarer (one pre-assembled ramp to set down, not three loose pieces). A set-up error is
# an experimenter's misplacement: the piece stays on the surface it was set on.
faults:
  - {kind: perception.missed_detection, probability: 0.01}
  - {kind: perception.false_detection, probability: 0.004}
  - {kind: perception.feature_pose_error, probability: 0.003}
  - {kind: navigation.drift, probability: 0.006}
  - {kind: hardware.lost_command, probability: 0.024}
  - {kind: hardware.encoder_miscalibration, probability: 0.2}
  - {kind: setup.misplaced_object, probability: 0.05, magnitude: 2.0, on_its_surface: true}
  - {kind: perception.camera_miscalibration, probability: 0.45, magnitude: 2.0}
# The task's propositions (data/tasks/experiment1.task) bound to what the robot perceives and does
# (rampart/planner/bindings.hpp).
bindings:
  sensors:
    pink_drawer: {seen: pink label}           # the drawers' label in the robot's belief
    drawer_open: {done: open_drawer}
    on_drawer: {done: climb_drawer}
    second_drawer_open: {done: open_second_drawer}
  actions:
    explore: {explore: pink label}
    open_drawer: {open_drawer: 1}             # the lowest drawer, under the label
    climb_drawer: {climb_onto: drawer 1}      # onto its contents; a ramp when no one climbs it
    open_second_drawer: {open_drawer: 2}
    inspect: {inspect: drawer 2}
