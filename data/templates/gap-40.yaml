# gap-40: a gap 30..80 mm wide, too wide for the wheels to roll over (30 mm, docs/simulation.md)
# between two surfaces at the same height, which a bridge of two wedges (160 mm) spans.
# Body x runs across the gap from the first end to the second. 40 mm cells: four columns of support on
# each side, 1 column of gap (at least one block deep, or unseen) in the middle, three rows wide.
# Sampled at cell centres, the template matches gaps that hold its gap cell's centre and are
# narrower than the span of its innermost supports (80 mm), measured across: the narrow gaps that
# gap-80 (over 40 mm) misses.
name: gap-40
kind: gap
structure: bridge-40
description: "gap 30-80 mm wide (nominal 40 mm), at least 80 mm deep"
cell_size_m: 0.04
unknown_likelihood: 0.7
functions:
  S: {type: band, low_m: -0.03, high_m: 0.03, width_m: 0.003}   # support, level with the first end
  G: {type: falling, center_m: -0.08, width_m: 0.01, unknown: 0.9}  # gap: a block deep or more; often unseen
grid:
  - SSSSGSSSS
  - SSSSGSSSS
  - SSSSGSSSS
reference: [0, 1]
ends: [[0, 1], [8, 1]]
