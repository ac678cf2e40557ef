#!/usr/bin/env bash
# check_rate_sweep.sh EXE TABLE OUT: the shipped rate sweep's summary against the model.
# Every converged row has a cavity traction that grows with the rate (the resistance
# σ_r^c(ȧ) increases with ȧ in the model's range, §4.1.6; the table is in rising rate), fronts ordered
# 1 > xD > xC > ȧ/C_L, the mass integral ½ to 1e-6 (∫ρ x dx over (x_a, 1), mass
# conservation, docs/equations/continuum.md), and the row at 0.135 the traction of Table 4.1's
# single run (the same code path: equal to 1e-12).  The row below the range has converged = 0.
set -eu
exe=$1; table=$2; out=$3
rm -rf "$out"
"$exe" sweep "$table" --out "$out/s" --workers 2 >/dev/null 2>&1 || true
"$exe" collect "$out/s" >/dev/null
"$exe" "$(dirname "$table")/../cavity_continuum_0135.toml" --out "$out/single" >/dev/null
single=$(awk -F, '$1 == "cavity" { print $4 }' "$out/single/state.csv")
awk -F, -v single="$single" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["converged"] == "0" { bad++; next }
  $c["status"] == "done" {
    a = $c["adot_over_CL"] + 0; s = $c["sigma_r_over_K0"] + 0; xd = $c["xD"] + 0; xc = $c["xC"] + 0
    if (n > 0 && !(a > last_a && s > last_s)) { print "not increasing at " a; exit 1 }
    if (!(1 > xd && xd > xc && xc > a)) { print "fronts out of order at " a; exit 1 }
    m = $c["mass_integral"] - 0.5; if (m < 0) m = -m; if (m > 1e-6) { print "mass integral off at " a; exit 1 }
    if (a == 0.135) { d = s / single - 1; if (d < 0) d = -d; if (d > 1e-12) { print "0.135 row " s " vs single run " single; exit 1 }; hit = 1 }
    last_a = a; last_s = s; n++
  }
  END { printf "%d converged rows increasing, %d not converged, 0.135 row = single run %s\n", n, bad, single
        exit !(n == 8 && bad == 1 && hit) }' "$out/s/summary.csv"
