# gap-80: a gap 40..120 mm wide
# between two surfaces at the same height, which a bridge of at most 480 mm (paper §III-B) spans.
# Body x runs across the gap from the first end to the second. 40 mm cells: four columns of support on
# each side, 2 columns of gap (at least one block deep, or unseen) in the middle, three rows wide.
# Sampled at cell centres, the template matches gaps wider than its 2 gap cells span (40 mm) and
# narrower than the span of its innermost supports (120 mm), measured across.
name: gap-80
kind: gap
structure: bridge-80
description: "gap 40-120 mm wide (nominal 80 mm), at least 80 mm deep"
cell_size_m: 0.04
unknown_likelihood: 0.7
functions:
  S: {type: band, low_m: -0.03, high_m: 0.03, width_m: 0.003}   # support, level with the first end
  G: {type: falling, center_m: -0.08, width_m: 0.01, unknown: 0.9}  # gap: a block deep or more; often unseen
grid:
  - SSSSGGSSSS
  - SSSSGGSSSS
  - SSSSGGSSSS
reference: [0, 1]
ends: [[0, 1], [9, 1]]
