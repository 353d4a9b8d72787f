#!/usr/bin/env bash
# Runs every benchmark program of the Release build (build/bin/bench_*), or those named on the command line.
set -euo pipefail
cd "$(dirname "$0")/.."
progs=("$@")
if [[ ${#progs[@]} -eq 0 ]]; then
  mapfile -t progs < <(ls build/bin/bench_* 2>/dev/null)
fi
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p')" >&2
for p in "${progs[@]}"; do
  echo "== $p" >&2
  "$p" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
done
