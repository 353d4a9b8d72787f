# Two wedges back to back over a gap of 30-80 mm (template gap-40): bridge-80's pieces, found by the
# narrower template.
name: bridge-40
kind: bridge
template: gap-40
target_m: 0.04
description: "two wedges, magnet faces joined"
pieces:
  - {kind: wedge, at: [0.04, 0, 0]}
  - {kind: wedge, at: [0.12, 0, 0], yaw_deg: 180}
