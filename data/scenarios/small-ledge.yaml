# Beyond the paper: the pink goal zone lies on a platform only 6 cm high. The design library's
# Proboscis climbs ledges up to 7 cm (climbUpLedge), so the robot reconfigures and climbs it
# unaided: nothing is built although a ramp's pieces lie nearby. Units: metres, degrees.
name: small-ledge
seed: 2018
task: ../tasks/experiment2.task
time_limit_s: 1800
world:
  floor_color: [150, 150, 160]
  objects:
    - {type: box, name: platform, center: [1.45, 0.0], size: [0.7, 0.9, 0.06], color: [120, 110, 100]}
    - {type: goal_zone, name: goal, color: pink, center: [1.55, 0.0], size: [0.25, 0.25]}
    - {type: wedge, name: wedge_a, center: [0.10, -0.40], yaw_deg: 0, tag: 21}
    - {type: wall, name: back_wall, center: [2.2, 0.0], size: [0.05, 4.0, 1.2]}
robot:
  pose: [0.2, 0.0, 0]
  configuration: Car
  # Proboscis is four modules (data/library/smores-ep.yaml)
  modules: 4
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
