#!/usr/bin/env bash
# Runs every libFuzzer target of the fuzz build for the given number of seconds each (default 20).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
status=0
for f in build-fuzz/fuzz/fuzz_*; do
  [[ -x "$f" ]] || continue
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
