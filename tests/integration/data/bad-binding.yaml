# Experiment II's world and task with a misspelt proposition in the bindings.
name: bad-binding
seed: 1
task: ../../../data/tasks/experiment2.task
world:
  objects:
    - {type: table, name: table, center: [0.0, 0.0], size: [2.0, 0.8, 0.74]}
    - {type: goal_zone, name: goal, color: pink, center: [0.65, 0.0], size: [0.25, 0.25]}
robot:
  pose: [-0.62, 0.0, 0]
bindings:
  sensors:
    goal_seen: {seen: pink zone}
    in_goal_zon: {inside: pink zone}
  actions: {explore: {explore: pink zone}, go_to_goal: {go_to: pink zone}}
