#!/usr/bin/env bash
# Runs libFuzzer targets of the fuzz build for the given number of seconds each (default 20):
#   scripts/run-fuzzers.sh [SECONDS [NAME…]]
# every target (build-fuzz/fuzz/fuzz_*), or only those named (mission_log, map_octomap_ot, …).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
status=0
targets=()
if (($#)); then
  for name in "$@"; do targets+=("build-fuzz/fuzz/fuzz_$name"); done
else
  targets=(build-fuzz/fuzz/fuzz_*)
fi
for f in "${targets[@]}"; do
  [[ -x "$f" ]] || { echo "!! no fuzz target $f" >&2; status=1; continue; }
  name=${f##*/fuzz_}
  corpus=build-fuzz/corpus/$name
  mkdir -p "$corpus"
  seeds=()
  [[ -d fuzz/corpus/$name ]] && seeds=(fuzz/corpus/$name)
  echo "== fuzz $name for ${seconds}s" >&2
  if ! "$f" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=0 \
       -artifact_prefix="build-fuzz/$name-" "$corpus" "${seeds[@]}" 2> "build-fuzz/$name.log"; then
    echo "!! $name found a problem: see build-fuzz/$name.log and build-fuzz/$name-*" >&2
    tail -30 "build-fuzz/$name.log" >&2
    status=1
  fi
done
exit $status
