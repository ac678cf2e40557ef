#!/usr/bin/env bash
# check_table_sweep.sh EXE TABLE BASE_SCENE OUT FAILED_ROW FAILED_EXIT COLUMN
# A sweep (`EXE sweep TABLE --scene BASE_SCENE --out OUT --workers 2`) end to end, for
# every module's `sweep`/`collect` (docs/scenes/sweeps.md):
#  - row FAILED_ROW fails with exit status FAILED_EXIT and its one-line error in
#    failed.json; every other row gets done.json; the sweep exits 1;
#  - a restart runs no finished row again (their done.json and run.json unchanged) and
#    tries the failed row again;
#  - collect writes summary.csv with the module's column COLUMN, the failed row with
#    its exit status and message;
#  - `--row K` alone (a job-array task) makes only row_K.
set -u
exe=$1; table=$2; base=$3; out=$4; bad=$5; bad_exit=$6; column=$7
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$out"
"$exe" sweep "$table" --scene "$base" --out "$out/s" --workers 2 >"$out.log" 2>&1; rc=$?
[ "$rc" -eq 1 ] || fail "sweep exit status $rc, expected 1 (one failed row): $(cat "$out.log")"
rows=$(($(grep -cv -e '^#' -e '^[[:space:]]*$' "$table") - 1))
for ((k = 0; k < rows; k++)); do
    d=$(printf '%s/s/row_%04d' "$out" "$k")
    if [ "$k" -eq "$bad" ]; then
        [ -f "$d/failed.json" ] || fail "row $k: no failed.json"
        [ ! -e "$d/done.json" ] || fail "row $k: done.json beside failed.json"
        grep -q "\"exit_code\": $bad_exit" "$d/failed.json" || fail "row $k: exit code not $bad_exit: $(cat "$d/failed.json")"
    else
        [ -f "$d/done.json" ] || fail "row $k: no done.json: $(cat "$d/stderr.txt")"
        [ -f "$d/run.json" ] || fail "row $k: no run.json"
    fi
done
d0=$(printf '%s/s/row_%04d' "$out" $((bad == 0 ? 1 : 0)))
m0=$(cat "$d0/done.json"); r0=$(cat "$d0/run.json")
"$exe" sweep "$table" --scene "$base" --out "$out/s" --workers 2 >"$out.log" 2>&1
grep -q "$((rows - 1)) skipped" "$out.log" || fail "restart did not skip the finished rows: $(cat "$out.log")"
grep -q "1 failed" "$out.log" || fail "restart did not try the failed row again: $(cat "$out.log")"
[ "$m0" = "$(cat "$d0/done.json")" ] || fail "a finished row's marker changed on restart"
[ "$r0" = "$(cat "$d0/run.json")" ] || fail "a finished row was run again on restart"
"$exe" collect "$out/s" >/dev/null || fail "collect failed"
s="$out/s/summary.csv"
head -1 "$s" | tr ',' '\n' | grep -qx "$column" || fail "summary.csv has no column $column: $(head -1 "$s")"
grep -q "^$bad,failed,$bad_exit," "$s" || fail "summary.csv lacks the failed row $bad (exit $bad_exit)"
[ "$(grep -c ',done,0,' "$s")" -ge $((rows - 1)) ] || fail "summary.csv lacks done rows"
k=$((rows - 1))
"$exe" sweep "$table" --scene "$base" --out "$out/array" --row "$k" >"$out.log" 2>&1
[ "$(ls "$out/array" | grep -c '^row_')" -eq 1 ] && [ -d "$(printf '%s/array/row_%04d' "$out" "$k")" ] ||
    fail "--row $k made other rows: $(ls "$out/array")"
echo "ok: $rows rows, row $bad failed with exit $bad_exit, restart skipped $((rows - 1)), summary has $column"
