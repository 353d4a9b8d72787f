# gap-160: a gap 120..200 mm wide (the paper's Experiment II: a 16 cm gap between two tables)
# between two surfaces at the same height, which a bridge of at most 480 mm (paper §III-B) spans.
# Body x runs across the gap from the first end to the second. 40 mm cells: four columns of support on
# each side, 4 columns of gap (at least one block deep, or unseen) in the middle, three rows wide.
# Sampled at cell centres, the template matches gaps wider than its 4 gap cells span (120 mm) and
# narrower than the span of its innermost supports (200 mm), measured across.
name: gap-160
kind: gap
structure: bridge-160
description: "gap 120-200 mm wide (nominal 160 mm), at least 80 mm deep"
cell_size_m: 0.04
unknown_likelihood: 0.7
functions:
  S: {type: band, low_m: -0.03, high_m: 0.03, width_m: 0.003}   # support, level with the first end
  G: {type: falling, center_m: -0.08, width_m: 0.01, unknown: 0.9}  # gap: a block deep or more; often unseen
grid:
  - SSSSGGGGSSSS
  - SSSSGGGGSSSS
  - SSSSGGGGSSSS
reference: [0, 1]
ends: [[0, 1], [11, 1]]
