name: unknown-key
task: unrealizable.task
flavour: strawberry
world:
  objects: []
robot:
  pose: [0, 0, 0]
