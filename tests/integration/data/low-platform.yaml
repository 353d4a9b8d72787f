# The pink goal zone on a platform 7.5 cm high, a ledge no configuration of the library climbs
# (the Proboscis takes 7 cm) that a ramp of one wedge reaches (its top 5 mm above the platform's);
# one wedge lies on the floor. A ramp riding this ledge rests 7.5 cm up, within the arm's lift, so
# it can be set back (tests/integration/scripted_policies_test.cpp). No injected faults.
# Units: metres, degrees.
name: low-platform
seed: 2018
task: ../../../data/tasks/experiment2.task
time_limit_s: 1800
expect: complete
expect_reason: "a ramp of one wedge ends within the step climbRamp takes of the 0.075 m ledge"
world:
  floor_color: [150, 150, 160]
  objects:
    - {type: box, name: platform, center: [1.45, 0.0], size: [0.7, 0.9, 0.075], color: [120, 110, 100]}
    - {type: goal_zone, name: goal, color: pink, center: [1.55, 0.0], size: [0.25, 0.25]}
    - {type: wedge, name: wedge_a, center: [0.35, -0.40], yaw_deg: 0, tag: 21}
    - {type: wall, name: back_wall, center: [2.2, 0.0], size: [0.05, 4.0, 1.2]}
robot: {pose: [0.2, 0.0, 0], configuration: Car, modules: 3}
materials: [wedge_a]
sensors:
  # the front camera raised as in Experiment I, so that the platform's top is seen
  front: {width: 320, height: 240, mount_height: 0.30}
faults: []
bindings:
  sensors:
    goal_seen: {seen: pink zone}
    in_goal_zone: {inside: pink zone}
  actions:
    explore: {explore: pink zone}
    go_to_goal: {go_to: pink zone}
