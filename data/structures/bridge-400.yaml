# A wedge, four blocks, a wedge (480 mm, the longest bridge that carries three modules at its centre,
# paper §III-B) over a gap of 360-440 mm (template gap-400).
name: bridge-400
kind: bridge
template: gap-400
target_m: 0.40
pieces:
  - {kind: wedge, at: [0.04, 0, 0]}
  - {kind: block, at: [0.12, 0, 0]}
  - {kind: block, at: [0.20, 0, 0]}
  - {kind: block, at: [0.28, 0, 0]}
  - {kind: block, at: [0.36, 0, 0]}
  - {kind: wedge, at: [0.44, 0, 0], yaw_deg: 180}
