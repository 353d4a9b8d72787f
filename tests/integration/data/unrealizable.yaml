# Experiment II's world with a task that cannot be synthesized.
name: unrealizable
seed: 1
task: unrealizable.task
world:
  objects:
    - {type: table, name: table, center: [0.0, 0.0], size: [2.0, 0.8, 0.74]}
    - {type: goal_zone, name: goal, color: pink, center: [0.65, 0.0], size: [0.25, 0.25]}
robot:
  pose: [-0.62, 0.0, 0]
  configuration: Car
  modules: 3
bindings:
  sensors: {goal_seen: {seen: pink zone}, in_goal_zone: {inside: pink zone}}
  actions: {explore: {explore: pink zone}, go_to_goal: {go_to: pink zone}}
