#!/usr/bin/env bash
# expect_clean.sh CODE TEXT OUT ALLOWED COMMAND... : numerical hostility.
# COMMAND, writing into the folder OUT (removed first), must end in a named error:
# exit status CODE (2 ConfigError, 3 NumericalError, 4 ValidityError) with one clear
# message on stderr that contains TEXT (expect_exit.sh) — and leave nothing
# half-written: afterwards OUT holds no file (hidden temp files included) other than
# those in ALLOWED (comma-separated names of complete files written before the
# computation started, e.g. scene.resolved.toml; "-" for none).
set -u
here=$(cd "$(dirname "$0")" && pwd)
code=$1; text=$2; out=$3; allowed=$4; shift 4
rm -rf "$out"
bash "$here/expect_exit.sh" "$code" "$text" "$@" || exit 1
[ -d "$out" ] || { echo "ok: $out not created"; exit 0; }
left=$(cd "$out" && find . -type f | sed 's|^\./||' | sort)
bad=""
for f in $left; do
    case ",$allowed," in *",$f,"*) ;; *) bad="$bad $f" ;; esac
done
if [ -n "$bad" ]; then echo "left behind in $out after the failure:$bad"; exit 1; fi
echo "ok: nothing half-written in $out (files: ${left:-none})"
