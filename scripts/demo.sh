#!/usr/bin/env bash
# The main job: the paper's Experiment II (Tosun et al., ICRA 2018, §V-B) end to end in the simulator.
# A robot on a table is told to reach a pink zone on another table 16 cm away; it perceives its world,
# finds the gap, decides to build a bridge from the two wedges and the block it sees, builds it,
# places it, crosses and reaches the goal. Then the real office OctoMap as an elevation map (the maps
# the planner works on can come from real scans too).
set -euo pipefail
cd "$(dirname "$0")/.."
rampart=build/bin/rampart
out=out/demo
mkdir -p "$out"

echo "== rampart demo: the paper's Experiment II (data/scenarios/experiment2.yaml), end to end"
status=0
"$rampart" run data/scenarios/experiment2.yaml --out "$out/experiment2" || status=$?
echo "-- exit status $status (0 completed, 3 cannot be completed, 1 run failed)"
echo "== mission log:  $out/experiment2/mission.json (open $out/experiment2/index.html, or: $rampart view $out/experiment2)"
echo "== pictures:     $out/experiment2/characterized-*.png (the robot's characterized map at each decision)"
echo "                 $out/experiment2/moments.png (key moments: start, picking up, assembled, placed, crossed, done)"

echo
echo "== the real office OctoMap (TUM RGB-D fr1/360) as an elevation map"
"$rampart" map convert data/real/freiburg1_360.bt "$out/map/office.yaml" --z-max 2.0
"$rampart" map render "$out/map/office.yaml" "$out/office.png"
echo "== outputs: $out/map/office.yaml (+ 16-bit height PNG), $out/office.png"
exit "$status"
