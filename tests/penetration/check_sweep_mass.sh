#!/usr/bin/env bash
# check_sweep_mass.sh EXE TABLE SCENE OUT: the sweep's summary against physics.  Rows 0 and
# 2 of sweep_data/table_sweep.csv differ only in the mass (1.6 kg, 3.2 kg).  For the rigid
# tunnel model m v dv/dz = -F(v) (4.33), P(v_s) = m ∫_0^{v_s} v/F(v) dv with F independent of
# m, so every bilinear/parabolic depth of row 2 is twice that of row 0 (to the quadrature's
# tolerance, run.depth_epsrel = 1e-10; checked to 1e-8 relative).  (Forrestal's model adds a
# mass-independent crater depth and is left out.)
set -eu
exe=$1; table=$2; scene=$3; out=$4
rm -rf "$out"
"$exe" sweep "$table" --scene "$scene" --out "$out" --workers 2 >/dev/null 2>&1 || true
"$exe" collect "$out" >/dev/null
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["status"] != "done" || ($c["model"] != "bilinear" && $c["model"] != "parabolic") { next }
  { k = $c["model"] "|" $c["mu"] "|" $c["v_s_m_s"]; d[$c["row"], k] = $c["depth_m"]; keys[k] = 1 }
  END {
    n = 0; worst = 0
    for (k in keys) {
      if (!((0, k) in d) || !((2, k) in d)) { print "missing " k; exit 1 }
      r = d[2, k] / d[0, k] / 2 - 1; if (r < 0) r = -r; if (r > worst) worst = r; n++
    }
    printf "%d depth pairs, worst |P(3.2 kg)/(2 P(1.6 kg)) - 1| = %.3g\n", n, worst
    exit !(n >= 8 && worst < 1e-8)
  }' "$out/summary.csv"
