# ledge-80: a one-block ledge (a step of one 80 mm block).
# Body x runs from the bottom (first end, on the lower region) to the top (second end, on the upper
# region). Four columns of floor, then four of top, 50 mm cells: 400 mm long, 150 mm wide (a ramp of
# 80 mm blocks and 45 degree wedges needs room to land at both ends). Heights are relative to the first
# end. The top must be 35..120 mm above the bottom (nominal 80 mm): from just over the floor band's
# 30 mm, so that a step a configuration climbs unaided (Proboscis, up to 70 mm) is a feature too.
name: ledge-80
kind: ledge
structure: ramp-80
description: "ledge 35-120 mm high (nominal 80 mm = 1 block)"
cell_size_m: 0.05
unknown_likelihood: 0.7
functions:
  F: {type: band, low_m: -0.03, high_m: 0.03, width_m: 0.003}    # floor: level with the first end
  T: {type: band, low_m: 0.035, high_m: 0.12, width_m: 0.003}     # top of the ledge
grid:
  - FFFFTTTT
  - FFFFTTTT
  - FFFFTTTT
reference: [0, 1]
ends: [[0, 1], [7, 1]]
