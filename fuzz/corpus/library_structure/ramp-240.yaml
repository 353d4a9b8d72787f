# A three-block ramp (template ledge-240).
name: ramp-240
kind: ramp
template: ledge-240
target_m: 0.24
description: "three wedges on stacks of 0, 1 and 2 blocks"
pieces:
  - {kind: block, at: [0.20, 0, 0]}
  - {kind: block, at: [0.12, 0, 0]}
  - {kind: wedge, at: [0.04, 0, 0]}
  - {kind: block, at: [0.20, 0, 0.08]}
  - {kind: wedge, at: [0.12, 0, 0.08]}
  - {kind: wedge, at: [0.20, 0, 0.16]}
