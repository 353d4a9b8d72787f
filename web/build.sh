#!/usr/bin/env bash
# Builds the mission viewer into OUT_DIR (CMake passes BUILD/share/rampart/web).
#
#   web/build.sh OUT_DIR
#
# Runs `npm ci` when node_modules does not match package-lock.json (from the npm registry or npm's cache;
# no browser or other binary is downloaded: playwright-core is used with Debian's /usr/bin/chromium), then
# `vite build` into OUT_DIR. Build directories share web/node_modules, so npm ci runs under a lock.
set -euo pipefail
out=${1:?usage: web/build.sh OUT_DIR}
here=$(cd "$(dirname "$0")" && pwd)
command -v npm >/dev/null || { echo "web/build.sh: npm is not installed (Debian: apt-get install npm)" >&2; exit 1; }
cd "$here"
exec 9>"${TMPDIR:-/tmp}/rampart-web-npm.lock"
flock 9
want=$(sha256sum package-lock.json | cut -d' ' -f1)
stamp=node_modules/.rampart-lock.sha256
if [[ ! -f $stamp || "$(cat "$stamp")" != "$want" ]]; then
  echo "web/build.sh: npm ci" >&2
  PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --prefer-offline --loglevel=error >&2
  echo "$want" > "$stamp"
fi
mkdir -p "$out"
node node_modules/vite/bin/vite.js build --outDir "$out" --emptyOutDir --logLevel error >&2
echo "web/build.sh: viewer built in $out" >&2
