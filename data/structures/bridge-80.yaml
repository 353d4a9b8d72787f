# Two wedges back to back over a gap of 40-120 mm (template gap-80).
name: bridge-80
kind: bridge
template: gap-80
target_m: 0.08
description: "two wedges, magnet faces joined"
pieces:
  - {kind: wedge, at: [0.04, 0, 0]}
  - {kind: wedge, at: [0.12, 0, 0], yaw_deg: 180}
