# A wedge, three blocks, a wedge (400 mm) over a gap of 280-360 mm (template gap-320).
name: bridge-320
kind: bridge
template: gap-320
target_m: 0.32
pieces:
  - {kind: wedge, at: [0.04, 0, 0]}
  - {kind: block, at: [0.12, 0, 0]}
  - {kind: block, at: [0.20, 0, 0]}
  - {kind: block, at: [0.28, 0, 0]}
  - {kind: wedge, at: [0.36, 0, 0], yaw_deg: 180}
