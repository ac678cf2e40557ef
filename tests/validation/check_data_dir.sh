#!/usr/bin/env bash
# brittle-validate finds data/material_parameters.json at run time: through --data DIR (a copy in a
# temporary folder, whose values the saturation case then reports), and a --data folder without the
# file is a command-line error (exit 2) that names --data and the file.
#   check_data_dir.sh BRITTLE_VALIDATE SOURCE_DATA_DIR WORK_DIR
set -euo pipefail
exe="$1" src="$2" work="$3"
rm -rf "$work"; mkdir -p "$work/data" "$work/empty"
cp "$src/material_parameters.json" "$work/data/"
"$exe" --quick --case saturation --data "$work/data" --out "$work/out" > "$work/ok.log" 2>&1
grep -q "own parameters read from $work/data/material_parameters.json" "$work/out/summary.json" "$work/out/index.html" \
  || { echo "check_data_dir: the saturation case did not read $work/data/material_parameters.json" >&2; exit 1; }
set +e
"$exe" --quick --case saturation --data "$work/empty" --out "$work/out2" > "$work/err.log" 2>&1
rc=$?
set -e
[ "$rc" = 2 ] || { echo "check_data_dir: --data without material_parameters.json exited $rc, not 2" >&2; cat "$work/err.log" >&2; exit 1; }
grep -q -- "--data" "$work/err.log" && grep -q "material_parameters.json" "$work/err.log" \
  || { echo "check_data_dir: the error does not name --data and material_parameters.json:" >&2; cat "$work/err.log" >&2; exit 1; }
echo "check_data_dir: --data read, missing file refused (exit 2)"
