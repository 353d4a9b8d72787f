# A one-block ramp: a single 45° wedge against a ledge of 35-120 mm (template ledge-80).
name: ramp-80
kind: ramp
template: ledge-80
target_m: 0.08
description: "one wedge"
pieces:
  - {kind: wedge, at: [0.04, 0, 0]}
