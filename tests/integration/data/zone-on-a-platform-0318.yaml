# A pink zone on a platform 0.318 m high, the robot (3 modules, front camera 0.30 m up) on the floor
# 1.3 m in front of it (tests/integration, integration_test.cpp "hidden zone"): from the floor the
# camera looks along the platform's top, and the zone on it is never seen. A box on the floor
# beside the way. No pieces. No injected faults.
name: zone-on-a-platform-0318
seed: 3
task: ../../../data/tasks/experiment2.task
time_limit_s: 1200
world:
  floor_color: [150, 150, 160]
  objects:
    - {type: box, name: platform, center: [1.6, 0.0], size: [0.8, 0.9, 0.318], color: [120, 110, 100]}
    - {type: goal_zone, name: goal, color: pink, center: [1.7, 0.05], size: [0.25, 0.25]}
    - {type: box, name: crate, center: [0.3, -1.0], size: [0.3, 0.3, 0.4], color: [90, 90, 140]}
robot: {pose: [-0.1, 0.0, 0.0], configuration: Car, modules: 3}
materials: []
sensors:
  front: {width: 320, height: 240, mount_height: 0.30}
faults: []
bindings:
  sensors:
    goal_seen: {seen: pink zone}
    in_goal_zone: {inside: pink zone}
  actions:
    explore: {explore: pink zone}
    go_to_goal: {go_to: pink zone}
