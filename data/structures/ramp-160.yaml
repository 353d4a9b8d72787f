# The two-block ramp of the paper's Experiment I (template ledge-160: the side of an open drawer).
# Written by hand, as the paper's were; `rampart structures design --ledge 0.16` generates the same.
name: ramp-160
kind: ramp
template: ledge-160
target_m: 0.16
description: "two wedges, one on a block: a 45° ramp 160 mm high"
pieces:                        # any order (the library orders the assembly); at: bottom-face centre [x, y, z] m, x up the ramp
  - {kind: block, at: [0.12, 0, 0]}
  - {kind: wedge, at: [0.04, 0, 0]}
  - {kind: wedge, at: [0.12, 0, 0.08]}
