#!/usr/bin/env bash
# `armbench sweep` on one machine (tests/sweep/CMakeLists.txt): the table is byte-identical for
# --jobs 1, --jobs 2 and three shards merged, and table.sqlite holds the same rows; a sweep whose point files were lost resumes and
# completes the same table; a diverging point is recorded and the sweep goes on; bad shards, merges
# of another sweep file and merges with missing points are refused with their documented status.
# Usage: sweep_cli_test.sh ARMBENCH_EXE SOURCE_DIR SCRATCH
set -uo pipefail
A=$1 SRC=$2 S=$3
tiny=$SRC/tests/sweep/data/tiny.yaml
rm -rf "$S" && mkdir -p "$S"
fail=0
check() {  # DESCRIPTION COMMAND...: the command must succeed
  local what=$1; shift
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; fail=1; fi
}
status() {  # EXPECTED FRAGMENT COMMAND...: exit status and a fragment of stderr
  local want=$1 fragment=$2; shift 2
  "$@" >"$S/out.txt" 2>"$S/err.txt"; local rc=$?
  if [ "$rc" = "$want" ] && grep -qF -- "$fragment" "$S/err.txt"; then echo "ok   exit $rc: $fragment"
  else echo "FAIL exit $rc (want $want), stderr: $(head -c 300 "$S/err.txt")"; fail=1; fi
}

check "jobs 1" "$A" sweep "$tiny" --out "$S/j1" --jobs 1 --quiet
check "jobs 2" "$A" sweep "$tiny" --out "$S/j2" --jobs 2 --quiet
check "jobs 1 and 2: one table" cmp "$S/j1/table.csv" "$S/j2/table.csv"
rows=$(($(wc -l < "$S/j1/table.csv") - 1))
check "8 points x (pid + sofc) x 6 joints = 96 rows ($rows)" test "$rows" = 96
check "8 point manifests" test "$(ls "$S/j1/points"/*.json | wc -l)" = 8
# A point's manifest names the `armbench run` that redoes it: the same rows.
rerun=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["cases"][0]["rerun"])' "$S/j1/points/p000005.json")
(cd "$S" && eval "\"$A\"${rerun#armbench} --quiet")
check "point 5's rerun command gives its rows" diff <(tail -n +2 "$S/sweep_point_5/case1/metrics.csv") <(cut -d, -f5-14 "$S/j1/points/p000005.csv")
for i in 1 2 3; do check "shard $i/3" "$A" sweep "$tiny" --out "$S/shard$i" --shard "$i/3" --jobs 1 --quiet; done
check "no table from a shard" test ! -e "$S/shard1/table.csv"
status 2 "2 point(s) missing: 2, 5" "$A" sweep merge "$S/shard1" "$S/shard2" --out "$S/partial"
check "no table from an incomplete merge" test ! -e "$S/partial/table.csv"
check "merge of three shards" "$A" sweep merge "$S/shard1" "$S/shard2" "$S/shard3" --out "$S/merged"
check "merged table = local table" cmp "$S/j1/table.csv" "$S/merged/table.csv"
check "merge into the first shard" "$A" sweep merge "$S/shard1" "$S/shard2" "$S/shard3"
check "first shard's table = local table" cmp "$S/j1/table.csv" "$S/shard1/table.csv"
# table.sqlite (src/sweep/sweep_sqlite.hpp): exactly table.csv's rows, and the same query results
# whatever --jobs or sharding; a partial merge (--allow-missing) lists its missing points.
check "table.sqlite = table.csv, one result for jobs 1, 2 and the merge" /usr/bin/python3 "$SRC/tests/sweep/sqlite_check.py" "$S/j1" "$S/j2" "$S/merged" "$S/shard1"
status 2 "3 point(s) missing: 0, 3, 6" "$A" sweep merge "$S/shard2" "$S/shard3" --out "$S/partial_db" --allow-missing
check "a partial merge's table.sqlite names the missing points" /usr/bin/python3 "$SRC/tests/sweep/sqlite_check.py" "$S/partial_db"

# Resume: two points lost (as a kill would lose the points running), the rest skipped.
rm "$S/j2/points/p000003.json" "$S/j2/points/p000006.csv" "$S/j2/table.csv"
"$A" sweep "$tiny" --out "$S/j2" --jobs 2 > "$S/resume.txt" 2>&1
check "resumed: 2 of 8 run, 6 resumed" grep -q "2 of 8 points in this run (6 resumed)" "$S/resume.txt"
check "resumed table = local table" cmp "$S/j1/table.csv" "$S/j2/table.csv"

# Refusals, before anything runs.
status 1 "expected I/N" "$A" sweep "$tiny" --out "$S/bad_shard" --shard 4/3
check "nothing written for a bad shard" test ! -e "$S/bad_shard"
sed -e 's/values: \[0.3, 3\]/values: [0.3, 2]/' -e "s#\.\./\.\./\.\./experiments/#$SRC/experiments/#" "$tiny" > "$S/other.yaml"
"$A" sweep "$S/other.yaml" --out "$S/other" --shard 1/8 --quiet >/dev/null 2>&1
status 2 "a shard of another sweep file" "$A" sweep merge "$S/j1" "$S/other" --out "$S/mixed"
status 2 "pass --force to replace it" "$A" sweep "$S/other.yaml" --out "$S/j1" --quiet
check "the refused sweep left j1 as it was" cmp "$S/j1/table.csv" "$S/merged/table.csv"
status 2 "nothing was written or removed" "$A" sweep "$tiny" --out "$SRC/tests/sweep" --quiet

# A point that diverges is recorded (class unstable, status diverged) and the others run.
sed -e 's/values: \[0.3, 3\]/values: [0.3]/' -e 's/^seeds: \[1, 2\]/seeds: [1]/' \
    -e 's#^axes:#axes:\n  - key: plant.actuators.J4.motor.kt\n    values: [0.053, 1.0e9]#' "$tiny" > "$S/diverge.yaml"
sed -i "s#\.\./\.\./\.\./experiments/#$SRC/experiments/#" "$S/diverge.yaml"
check "a sweep with a diverging point finishes" "$A" sweep "$S/diverge.yaml" --out "$S/diverge" --quiet
check "its rows say diverged / unstable" grep -q ",unstable,,,diverged,\"the simulation diverged" "$S/diverge/table.csv"
check "the other points ran" grep -q "^0,0.053,.*,ok,$" "$S/diverge/table.csv"
check "table.sqlite holds the quoted error messages as table.csv does" /usr/bin/python3 "$SRC/tests/sweep/sqlite_check.py" "$S/diverge"
# sweep slurm refuses an --out on a memory filesystem (node-local) unless --allow-local-out.
shm=/dev/shm/armbench_sweep_cli_$$
if [ "$(stat -f -c %T /dev/shm 2>/dev/null)" = tmpfs ] && [ ! -e "$shm" ]; then
  status 2 "--allow-local-out" "$A" sweep slurm "$tiny" --out "$shm/s" --tasks 2 --sbatch /bin/false
  check "nothing created on tmpfs" test ! -e "$shm"
  status 0 "memory filesystem" "$A" sweep slurm "$tiny" --out "$shm/s" --tasks 2 --dry-run --allow-local-out
  check "a dry run creates nothing" test ! -e "$shm"
else
  echo "skip /dev/shm is not a tmpfs here: the node-local --out check is not exercised"
fi
[ "$fail" = 0 ] && echo "all sweep CLI checks passed"
exit "$fail"
