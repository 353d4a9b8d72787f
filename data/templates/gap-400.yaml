# gap-400: a gap 360..440 mm wide (the widest a 480 mm bridge spans with 20 mm of support on each side,
# library::kMinBridgeSupport_m) between two surfaces at the same height, which a bridge of at most 480 mm
# (paper §III-B) spans. Body x runs across the gap from the first end to the second. 40 mm cells: four
# columns of support on each side, 10 columns of gap (at least one block deep, or unseen) in the middle,
# three rows wide. Sampled at cell centres, the template matches gaps 360-440 mm wide, measured across
# (one cell less and one cell more than its gap cells span), as the narrower gap templates do.
name: gap-400
kind: gap
structure: bridge-400
description: "gap 360-440 mm wide (nominal 400 mm), at least 80 mm deep"
cell_size_m: 0.04
unknown_likelihood: 0.7
functions:
  S: {type: band, low_m: -0.03, high_m: 0.03, width_m: 0.003}   # support, level with the first end
  G: {type: falling, center_m: -0.08, width_m: 0.01, unknown: 0.9}  # gap: a block deep or more; often unseen
grid:
  - SSSSGGGGGGGGGGSSSS
  - SSSSGGGGGGGGGGSSSS
  - SSSSGGGGGGGGGGSSSS
reference: [0, 1]
ends: [[0, 1], [17, 1]]
