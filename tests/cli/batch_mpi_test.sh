#!/usr/bin/env bash
# `mpirun -np 2 rampart batch …` on this machine (docs/batch.md):
#   1. the table on rank 0 equals the one `--jobs 2` prints for the same seeds, and --json holds the same
#      outcomes and ending codes, with "ranks": 2;
#   2. a generated batch (batch --generate): the same table and --json outcomes as --jobs 2, each world
#      drawn and written by every rank;
#   3. a rank killed mid-batch: rank 0 names the seeds missing, prints no table, the job exits non-zero.
# usage: batch_mpi_test.sh MPIEXEC RAMPART SOURCE_DIR WORK_DIR
set -u
mpiexec=$1 rampart=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # root in containers and CI
export OMPI_MCA_rmaps_base_oversubscribe=1                       # 2 ranks even on a 1-core machine
# when a rank dies mpirun sends the others SIGTERM, then SIGKILL after this many seconds (default 1):
# on a loaded machine rank 0 may need longer than 1 s to be scheduled and name the missing seeds
export OMPI_MCA_odls_base_sigkill_timeout=10
fail() { echo "FAIL: $*"; exit 1; }
# RAMPART_MPI_ASAN_OPTIONS (set by tests/cli/CMakeLists.txt under the sanitizers): the ranks' ASAN_OPTIONS
mpi=(env ${RAMPART_MPI_ASAN_OPTIONS:+ASAN_OPTIONS=$RAMPART_MPI_ASAN_OPTIONS} "$mpiexec")
mpirun() { "${mpi[@]}" "$@"; }

# 1. Experiment I without recovery, seeds 1-4: successes and failures of several kinds
batch=(batch "$src/data/scenarios/experiment1.yaml" --runs 4 --seed 1 --no-recovery)
"$rampart" "${batch[@]}" --jobs 2 --json "$work/jobs.json" >"$work/jobs.out" 2>"$work/jobs.err" ||
  fail "rampart batch --jobs 2: $(cat "$work/jobs.err")"
mpirun -np 2 "$rampart" "${batch[@]}" --jobs 1 --json "$work/mpi.json" >"$work/mpi.out" 2>"$work/mpi.err" ||
  fail "mpirun -np 2 rampart batch: $(cat "$work/mpi.err")"
cmp "$work/jobs.out" "$work/mpi.out" || fail "tables differ: $(cat "$work/jobs.out") --- $(cat "$work/mpi.out")"
grep -q "^experiment1.yaml: 4 runs" "$work/mpi.out" || fail "no table: $(cat "$work/mpi.out")"
grep -q "experiment1.yaml on 2 ranks: 4/4 runs" "$work/mpi.err" || fail "no progress of both ranks: $(cat "$work/mpi.err")"
python3 - "$work/jobs.json" "$work/mpi.json" <<'PY' || fail "--json differs"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["outcomes"] == b["outcomes"], (a["outcomes"], b["outcomes"])
assert a["table"] == b["table"] and a["counts"] == b["counts"]
assert a["codes"] == b["codes"] and sum(r["runs"] for r in b["codes"]) == 4, (a["codes"], b["codes"])
assert all(o["code"] for o in b["outcomes"]), b["outcomes"]
assert (a["ranks"], b["ranks"]) == (1, 2), (a["ranks"], b["ranks"])
assert [o["seed"] for o in b["outcomes"]] == [1, 2, 3, 4]
PY

# 2. three generated gap worlds without faults; both batches write the same worlds to the same
#    directory, so that the tables (which name the worlds' files) compare byte for byte
gen=(batch --generate gap --runs 3 --seed 3 --fault-scale 0 --no-recovery --worlds "$work/worlds")
"$rampart" "${gen[@]}" --jobs 2 --json "$work/gen-jobs.json" >"$work/gen-jobs.out" 2>"$work/gen-jobs.err" ||
  fail "rampart batch --generate --jobs 2: $(cat "$work/gen-jobs.err")"
mpirun -np 2 "$rampart" "${gen[@]}" --jobs 1 --json "$work/gen-mpi.json" >"$work/gen-mpi.out" \
  2>"$work/gen-mpi.err" || fail "mpirun -np 2 rampart batch --generate: $(cat "$work/gen-mpi.err")"
cmp "$work/gen-jobs.out" "$work/gen-mpi.out" ||
  fail "generated tables differ: $(cat "$work/gen-jobs.out") --- $(cat "$work/gen-mpi.out")"
grep -q "^gap worlds generated from seed 3 in $work/worlds: 3 runs" "$work/gen-mpi.out" ||
  fail "no generated table: $(cat "$work/gen-mpi.out")"
grep -q "^feasible worlds completed: " "$work/gen-mpi.out" || fail "no worlds line: $(cat "$work/gen-mpi.out")"
grep -q "gap worlds from seed 3 on 2 ranks: 3/3 runs" "$work/gen-mpi.err" ||
  fail "no progress of both ranks: $(cat "$work/gen-mpi.err")"
python3 - "$work/gen-jobs.json" "$work/gen-mpi.json" "$work/worlds" <<'PY' || fail "generated --json differs"
import json, os, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["outcomes"] == b["outcomes"], (a["outcomes"], b["outcomes"])
assert a["table"] == b["table"] and a["judgements"] == b["judgements"]
assert a["codes"] == b["codes"] and sum(r["runs"] for r in b["codes"]) == 3, (a["codes"], b["codes"])
assert (a["ranks"], b["ranks"]) == (1, 2), (a["ranks"], b["ranks"])
assert [o["seed"] for o in b["outcomes"]] == [3, 4, 5]
for o in b["outcomes"]:
    assert o["scenario"] == os.path.join(sys.argv[3], "gap-%d.yaml" % o["seed"]), o
    assert os.path.isfile(o["scenario"]), o
PY

# 3. rank 1 killed once rank 0 gathers: the no-build world, seeds 5-10 (rank 1 runs 6, 8, 10, a few
#    seconds each, so its last seed is still missing when the first run of the job has ended)
#    (exec'd in the background subshell, so that $! is mpiexec itself, whose children are the ranks)
(exec "${mpi[@]}" -np 2 \
  "$rampart" batch "$src/data/scenarios/no-build.yaml" --runs 6 --seed 5 --jobs 1 \
  >"$work/die.out" 2>"$work/die.err") &
job=$!
victim=""
for _ in $(seq 100); do  # up to 10 s for rank 1 to start: a child of this mpirun, rank 1
  for pid in $(pgrep -P "$job"); do
    if tr '\0' '\n' 2>/dev/null <"/proc/$pid/environ" | grep -qx "OMPI_COMM_WORLD_RANK=1"; then
      victim=$pid
    fi
  done 2>/dev/null
  [ -n "$victim" ] && break
  sleep 0.1
done
[ -n "$victim" ] || { kill "$job"; fail "rank 1 never started"; }
for _ in $(seq 600); do  # up to 60 s for rank 0 to be gathering: its first progress line
  grep -q " runs, " "$work/die.err" && break
  sleep 0.1
done
kill -9 "$victim"
wait "$job"; status=$?
[ "$status" -ne 0 ] || fail "the job exited 0 with a rank killed"
[ ! -s "$work/die.out" ] || fail "a table was printed with runs missing: $(cat "$work/die.out")"
grep -q "seeds missing (.*10" "$work/die.err" || fail "rank 0 did not name the missing seeds: $(cat "$work/die.err")"
echo "PASS"
