#!/bin/bash
# Side by side: two rampart-synth binaries on the slugs suite, alternating spec by spec so that both
# run under the same load (docs/PERFORMANCE.md, "GR(1) synthesis").
#
#   bench/synth_side_by_side.sh BASELINE_BIN NEW_BIN OUT.tsv [SPEC_REGEX]
#
# Runs the specs of tests/data/slugs/expected.tsv whose .slugsin name matches SPEC_REGEX (default:
# all) and that slugs solved (a recorded time; RAMPART_SYNTH_BENCH_SET=unsolved: those it did not,
# all: both), each as `nice -n 10 bash -c 'ulimit -t LIMIT; exec BIN -q SPEC'` under /usr/bin/time
# (LIMIT: $RAMPART_SYNTH_BENCH_TIMEOUT, default 60 CPU s), the baseline first on odd rows and second
# on even ones. OUT.tsv: spec, slugs' recorded seconds, expected verdict, then per binary the CPU
# seconds (user + system of the whole process, or ">LIMIT"), the peak resident memory in MB and the
# verdict printed.
set -euo pipefail
if [ $# -lt 3 ]; then sed -n '2,14p' "$0"; exit 2; fi
base=$1 new=$2 out=$3 filter=${4:-.}
limit=${RAMPART_SYNTH_BENCH_TIMEOUT:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
specs=$root/tests/data/slugs/specs
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

run() {  # bin spec -> "seconds<TAB>MB<TAB>verdict"
  local verdict rc=0 u s m
  /usr/bin/time -f '%U %S %M' -o "$tmp/time" nice -n 10 bash -c \
    "ulimit -t $limit; exec \"\$0\" -q \"\$1\"" "$1" "$2" >"$tmp/stdout" 2>/dev/null || rc=$?
  verdict=$(head -n 1 "$tmp/stdout")
  # (time prepends a line when the command fails)
  read -r u s m < <(tail -n 1 "$tmp/time") || true
  if [ -z "${u:-}" ] || [ "$rc" -ne 0 ] || [ -z "$verdict" ]; then
    printf '>%s\t%d\t-' "$limit" $(( ${m:-0} / 1024 ))
  else
    printf '%.2f\t%d\t%s' "$(echo "$u + $s" | bc)" $(( m / 1024 )) "$verdict"
  fi
}

printf 'spec\tslugs_seconds\texpected\tbase_s\tbase_mb\tbase_verdict\tnew_s\tnew_mb\tnew_verdict\n' >"$tmp/out"
row=0
while IFS=$'\t' read -r slugsin _ verdict _ slugs_s _; do
  [ "$slugsin" = slugsin ] && continue
  echo "$slugsin" | grep -Eq -- "$filter" || continue
  case "${RAMPART_SYNTH_BENCH_SET:-solved}:$slugs_s" in
    solved:\>*|unsolved:[0-9]*) continue ;;
  esac
  row=$((row + 1))
  if [ $((row % 2)) -eq 1 ]; then
    b=$(run "$base" "$specs/$slugsin"); n=$(run "$new" "$specs/$slugsin")
  else
    n=$(run "$new" "$specs/$slugsin"); b=$(run "$base" "$specs/$slugsin")
  fi
  printf '%s\t%s\t%s\t%s\t%s\n' "$slugsin" "$slugs_s" "$verdict" "$b" "$n" >>"$tmp/out"
done <"$root/tests/data/slugs/expected.tsv"
mv "$tmp/out" "$out"
