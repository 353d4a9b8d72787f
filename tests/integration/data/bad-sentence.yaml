name: bad-sentence
task: bad-sentence.task
world:
  objects:
    - {type: table, name: table, center: [0.0, 0.0], size: [2.0, 0.8, 0.74]}
robot:
  pose: [-0.62, 0.0, 0]
