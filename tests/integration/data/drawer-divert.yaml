# Experiment I's world with a green zone on the floor that appears while the robot works
# (tests/integration/preemption_test.cpp sets the time of its appearance). No injected faults: the
# sensor and odometry noise only. Units: metres, degrees.
name: drawer-divert
seed: 2018
task: drawer-divert.task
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
    - {type: goal_zone, name: green_zone, color: green, center: [0.30, 0.70], size: [0.25, 0.25]}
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
faults: []
world_events:
  - {kind: appear, object: green_zone, at_s: 100000}
bindings:
  sensors:
    pink_drawer: {seen: pink label}
    drawer_open: {done: open_drawer}
    on_drawer: {done: climb_drawer}
    green_seen: {seen: green zone}
    in_green: {inside: green zone}
  actions:
    explore: {explore: pink label}
    open_drawer: {open_drawer: 1}
    climb_drawer: {climb_onto: drawer 1}
    go_green: {go_to: green zone}
