#!/usr/bin/env bash
# The main job. Until the experiments exist, it converts the real office OctoMap (TUM RGB-D fr1/360,
# data/real/freiburg1_360.bt) into an elevation map and renders it.
set -euo pipefail
cd "$(dirname "$0")/.."
rampart=build/bin/rampart
out=out/demo
mkdir -p "$out"

echo "== rampart demo: the real office OctoMap (TUM RGB-D fr1/360) as an elevation map"
echo "-- converting data/real/freiburg1_360.bt (2 cm voxels) with a ceiling cut at 2.0 m"
"$rampart" map convert data/real/freiburg1_360.bt "$out/map/office.yaml" --z-max 2.0
echo "-- the map:"
"$rampart" map info "$out/map/office.yaml"
echo "-- rendering"
"$rampart" map render "$out/map/office.yaml" "$out/office.png"
echo "== outputs: $out/map/office.yaml + office.png (the native map: YAML + 16-bit height PNG), $out/office.png (the picture)"
