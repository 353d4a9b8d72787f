# A wedge, two blocks, a wedge over a gap of 200-280 mm (template gap-240).
name: bridge-240
kind: bridge
template: gap-240
target_m: 0.24
pieces:
  - {kind: wedge, at: [0.04, 0, 0]}
  - {kind: block, at: [0.12, 0, 0]}
  - {kind: block, at: [0.20, 0, 0]}
  - {kind: wedge, at: [0.28, 0, 0], yaw_deg: 180}
