# The paper's bridge (Experiment II): two wedges and a block over the 16 cm gap between two tables
# (template gap-160: 120-200 mm).
name: bridge-160
kind: bridge
template: gap-160
target_m: 0.16
description: "the paper's bridge: a wedge up, a block, a wedge down"
pieces:                        # any order (the library orders the assembly); x across the gap
  - {kind: wedge, at: [0.04, 0, 0]}
  - {kind: block, at: [0.12, 0, 0]}
  - {kind: wedge, at: [0.20, 0, 0], yaw_deg: 180}
