# ledge-160: a two-block ledge, e.g. the side of an open drawer (paper, Experiment I).
# Body x runs from the bottom (first end, on the lower region) to the top (second end, on the upper
# region). Four columns of floor, then four of top, 50 mm cells: 400 mm long, 150 mm wide (a ramp of
# 80 mm blocks and 45 degree wedges needs room to land at both ends). Heights are relative to the first
# end. The top must be 120..200 mm above the bottom (nominal 160 mm).
name: ledge-160
kind: ledge
structure: ramp-160
description: "ledge 120-200 mm high (nominal 160 mm = 2 blocks)"
cell_size_m: 0.05
unknown_likelihood: 0.7
functions:
  F: {type: band, low_m: -0.03, high_m: 0.03, width_m: 0.003}    # floor: level with the first end
  T: {type: band, low_m: 0.12, high_m: 0.2, width_m: 0.003}      # top of the ledge
grid:
  - FFFFTTTT
  - FFFFTTTT
  - FFFFTTTT
reference: [0, 1]
ends: [[0, 1], [7, 1]]
