#!/usr/bin/env bash
# The mission viewer's end-to-end test (CTest: web.viewer_e2e).
#
#   tests/web/run-e2e.sh RAMPART_BIN BUILD_DIR --log MISSION.json    # view a given mission log
#   tests/web/run-e2e.sh RAMPART_BIN BUILD_DIR --run SCENARIO.yaml   # run a mission, view what it wrote
#
# Builds the viewer (npm ci + vite build, web/build.sh) into BUILD_DIR/share/rampart/web, writes a viewer
# directory, and drives Debian's Chromium headless over it (tests/web/e2e.mjs). Exits 77 (CTest: skipped)
# only when node or npm is absent.
set -euo pipefail
rampart=${1:?usage: run-e2e.sh RAMPART_BIN BUILD_DIR --log FILE|--run SCENARIO}
build=${2:?}
mode=${3:?}
input=${4:?}
src=$(cd "$(dirname "$0")/../.." && pwd)

if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "SKIPPED: the web viewer e2e test needs node and npm, which are not installed"
  exit 77
fi
if [[ ! -x /usr/bin/chromium ]]; then
  echo "FAILED: /usr/bin/chromium is missing; scripts/install-deps.sh installs Debian's chromium" >&2
  exit 1
fi

"$src/web/build.sh" "$build/share/rampart/web"

work="$build/test-tmp/web-e2e"
rm -rf "$work"
mkdir -p "$work"
# rampart finds the viewer it was built with (BUILD_DIR/share/rampart/web), not one from the environment
unset RAMPART_WEB_DIR
case "$mode" in
  --log) "$rampart" view "$work/viewer" --log "$input" --no-serve ;;
  --run) "$rampart" run "$input" --seed 1 --out "$work/viewer" ;;
  *) echo "run-e2e.sh: expected --log FILE or --run SCENARIO, got $mode" >&2; exit 2 ;;
esac

node "$src/tests/web/e2e.mjs" --rampart "$rampart" --viewer "$work/viewer" --work "$work"
