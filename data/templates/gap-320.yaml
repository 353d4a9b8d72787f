# gap-320: a gap 280..360 mm wide
# between two surfaces at the same height, which a bridge of at most 480 mm (paper §III-B) spans.
# Body x runs across the gap from the first end to the second. 40 mm cells: four columns of support on
# each side, 8 columns of gap (at least one block deep, or unseen) in the middle, three rows wide.
# Sampled at cell centres, the template matches gaps wider than its 8 gap cells span (280 mm) and
# narrower than the span of its innermost supports (360 mm), measured across.
name: gap-320
kind: gap
structure: bridge-320
description: "gap 280-360 mm wide (nominal 320 mm), at least 80 mm deep"
cell_size_m: 0.04
unknown_likelihood: 0.7
functions:
  S: {type: band, low_m: -0.03, high_m: 0.03, width_m: 0.003}   # support, level with the first end
  G: {type: falling, center_m: -0.08, width_m: 0.01, unknown: 0.9}  # gap: a block deep or more; often unseen
grid:
  - SSSSGGGGGGGGSSSS
  - SSSSGGGGGGGGSSSS
  - SSSSGGGGGGGGSSSS
reference: [0, 1]
ends: [[0, 1], [15, 1]]
