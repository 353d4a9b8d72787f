# Test fixture: the edge of an office desk, about 0.75 m above the floor (the real OctoMap
# data/real/freiburg1_360.bt). Floor columns, one don't-care column over the desk's edge (real edges are
# ragged in a 2 cm OctoMap), then desk-top columns; 50 mm cells, three rows.
name: ledge-750
kind: ledge
structure: ramp-750
description: "desk edge 0.60-0.90 m above the floor"
cell_size_m: 0.05
unknown_likelihood: 0.7
functions:
  F: {type: band, low_m: -0.05, high_m: 0.05, width_m: 0.01}
  T: {type: band, low_m: 0.60, high_m: 0.90, width_m: 0.01}
  ".": {type: constant, value: 1.0}
grid:
  - FFFF.TTTT
  - FFFF.TTTT
  - FFFF.TTTT
reference: [0, 1]
ends: [[0, 1], [8, 1]]
