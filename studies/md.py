"""MD tests of the monograph on the lattice engine (scripts/results-md): docs/results/md/ and docs/results/md.md.

Functions only; run as `python3 -m studies.md FUNCTION ARGS...` (see main).
"""
import csv
import json
import math
import os
import subprocess
import sys
import tomllib


def write_page(argv):
    """Analyses the MD runs, writes docs/results/md/ and md.md. argv: [prog, work, res, root, wall_s, quick]."""
    work, res, root, wall, quick = argv[1], argv[2], argv[3], int(argv[4]), argv[5]
    CL = 9.0

    def J(name): return json.load(open(f"{work}/{name}/run.json"))
    def rows(name, f): return list(csv.DictReader(open(f"{work}/{name}/{f}")))
    def copy(name, f, dst):
        with open(f"{work}/{name}/{f}") as a, open(f"{res}/{dst}", "w") as b: b.write(a.read())
    def copy_thin(name, f, dst, max_rows=1500):  # every k-th row (first and last kept)
        lines = open(f"{work}/{name}/{f}").read().splitlines()
        head, body = lines[0], lines[1:]
        k = max(1, len(body) // max_rows)
        keep = body[::k] + ([body[-1]] if body and (len(body) - 1) % k else [])
        open(f"{res}/{dst}", "w").write("\n".join([head] + keep) + "\n")
    def gp(script):
        subprocess.run(["gnuplot"], input=script, text=True, cwd=res, check=True)
    def f3(x): return "–" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.3g}"
    runs_wall = sum(json.load(open(f"{work}/{d}/run.json")).get("wall_time_s", 0) for d in sorted(os.listdir(work))
                    if os.path.isfile(f"{work}/{d}/run.json"))
    summary = {"wall_s": wall, "runs_wall_s": round(runs_wall, 1), "quick": bool(quick)}
    svg = "set terminal svg size 720,480 font 'Helvetica,13' background rgb 'white'\n"

    # ---------------- Appendix D
    d1 = {k: J(k) for k in ["d1_ideal", "d1_ideal_narrow", "d1_moderate", "d1_strong"]}
    for k in d1: copy_thin(k, "history.csv", f"{k}_history.csv")
    summary["appendix_d"] = {k: {q: v[q] for q in ["nx", "ny", "alpha_l", "beta_l", "t0", "E_st", "E_lt", "nu_lt", "t_transition_over_t0", "C11", "E_born"]} for k, v in d1.items()}
    gp(svg + f"""set datafile separator ','
set output 'fig_D1a.svg'
set xlabel 't / t_0  (t_0 = 2π l_c/C_L)'; set ylabel 'σ_y / ε̇*'; set key left top; set xrange [0:20]
plot 'd1_ideal_history.csv' u 2:7 every ::1 w l lw 2 t 'ideal (α_l = β_l = 1)', \
     'd1_moderate_history.csv' u 2:7 every ::1 w l lw 2 t 'α_l = 0.4, β_l = 0.6', \
     'd1_strong_history.csv' u 2:7 every ::1 w l lw 2 t 'α_l = 0.02, β_l = 0.6', \
     {d1['d1_ideal']['C11']}*x*{d1['d1_ideal']['t0']} dt 2 lc 'black' t 'slope C11 = 64.95', \
     {d1['d1_ideal']['E_born']}*x*{d1['d1_ideal']['t0']} dt 3 lc 'gray' t 'slope E^{{(ε)}} = 57.74'
""")
    gp(svg + """set datafile separator ','
set output 'fig_D1b.svg'
set xlabel 't / t_0'; set ylabel 'ν^{(ε)} = −ε_x/ε_y'; set key right bottom; set yrange [0:0.45]
plot 'd1_ideal_history.csv' u 2:8 every ::1 w l lw 2 t 'ideal', 'd1_moderate_history.csv' u 2:8 every ::1 w l lw 2 t 'α_l = 0.4', \
     'd1_strong_history.csv' u 2:8 every ::1 w l lw 2 t 'α_l = 0.02', 1.0/3 dt 2 lc 'black' t '1/3', 0.25 dt 3 lc 'gray' t '1/4'
""")

    # ---------------- concrete
    cnames = ["concrete_low", "concrete_high", "concrete_v0.003", "concrete_v0.01", "concrete_low_epscr1", "concrete_high_epscr1",
              "concrete_low_rollers", "concrete_low_epscr1_rollers", "concrete_low_epscr0.0125", "concrete_low_epscr0.015",
              "concrete_low_epscr0.02", "concrete_low_epscr0.03", "concrete_low_epscr0.04",
              "concrete_v0.001", "concrete_v0.002", "concrete_high_epscr0.03"]
    conc = {k: J(k) for k in cnames}
    for k in cnames:
        copy(k, "profile.csv", f"{k}_profile.csv")
    png = "set terminal pngcairo size 560,760 font 'Helvetica,11' background rgb 'white'\n"
    summary["concrete"] = {k: {q: v[q] for q in ["v_over_CL", "broken_links", "damage", "broken_in_matrix_fraction", "momentum_y", "kinetic0",
                                                 "peak_damage_depth", "damaged_band_fraction", "flyer_thickness", "target_thickness", "transected", "scab_thickness",
                                                 "aggregate_area_fraction", "aggregate_stiffness_ratio", "particles", "steps", "dt"]}
                           for k, v in conc.items()}
    for k in cnames:
        summary["concrete"][k]["eps_cr"] = tomllib.loads(conc[k]["scene"])["lattice"]["eps_cr"]  # the resolved scene of the run
        summary["concrete"][k]["strain_ratio"] = conc[k]["v_over_CL"] / 2 / summary["concrete"][k]["eps_cr"]  # pulse strain v_P/(2 C_L) over eps_cr
        summary["concrete"][k]["periodic_x"] = bool(conc[k].get("periodic_x", False))
        summary["concrete"][k]["rollers"] = bool(conc[k].get("rollers", False))
    gp(png + f"""set datafile separator ','
set output 'fig_3_16b.png'; set size ratio -1; unset key; set title 'aggregates (black, k_a = 4 k) in the matrix (grey); target below, flyer above'
plot '{work}/concrete_low/particles.csv' u 1:($3==1?$2:1/0) every ::1 w p pt 7 ps 0.25 lc 'black' t '', '' u 1:($3==0?$2:1/0) every ::1 w p pt 7 ps 0.25 lc rgb '#bbbbbb' t ''
""")
    for k, tag in [("concrete_low", "3_17a"), ("concrete_high", "3_17b"), ("concrete_low_epscr1", "3_17a_epscr1"), ("concrete_high_epscr1", "3_17b_epscr1"),
                   ("concrete_low_epscr0.03", "3_17a_epscr3"), ("concrete_high_epscr0.03", "3_17b_epscr3"), ("concrete_v0.002", "3_17a_v0.002")]:
        v = conc[k]
        gp(png + f"""set datafile separator ','
set output 'fig_{tag}.png'; set size ratio -1; unset key
set title 'broken links at the end, v_P = {v['v_over_CL']} C_L, ε_{{cr}} = {summary['concrete'][k]['eps_cr']*100:g} % ({100*v['damage']:.3g} % broken)'
plot '{work}/{k}/broken_links.csv' u 1:2:3:4 every ::1 w vectors nohead lc rgb '#d62728' t ''
""")
    gp(svg + """set datafile separator ','
set output 'fig_3_17_profiles.svg'; set xlabel 'depth from the target free surface / l_c'; set ylabel 'broken fraction of links'
set key outside right; set yrange [0:1.05]
plot 'concrete_v0.003_profile.csv' u 1:2 every ::1 w lp t 'ε_{cr} 0.1 %, 0.003 C_L', 'concrete_v0.01_profile.csv' u 1:2 every ::1 w lp t '0.1 %, 0.01 C_L', \
     'concrete_low_profile.csv' u 1:2 every ::1 w lp t '0.1 %, 0.04 C_L', 'concrete_high_profile.csv' u 1:2 every ::1 w lp t '0.1 %, 0.24 C_L', \
     'concrete_low_epscr1_profile.csv' u 1:2 every ::1 w lp t '1 %, 0.04 C_L', 'concrete_high_epscr1_profile.csv' u 1:2 every ::1 w lp t '1 %, 0.24 C_L', \
     'concrete_low_epscr0.03_profile.csv' u 1:2 every ::1 w lp lw 2 t '3 %, 0.04 C_L', 'concrete_v0.002_profile.csv' u 1:2 every ::1 w lp lw 2 t '0.1 %, 0.002 C_L'
""")

    # ---------------- Taylor: fragments (Fig. 3.1)
    tf = J("taylor_fragments")
    copy("taylor_fragments", "fragments.csv", "taylor_fragments.csv")
    fit = tf["fit"]
    summary["taylor_fragments"] = {q: tf[q] for q in ["nx", "ny", "v_over_CL", "fragments", "largest_fragment", "eroded_fraction", "fit", "energy_drift", "steps"]}
    # the two branches of the fit, drawn through the data (intercepts from the points on each side)
    fr = [(float(r["size"]), float(r["cumulative_count"])) for r in rows("taylor_fragments", "fragments.csv")]
    def icpt(pts, m):  # least-squares intercept of log N for a fixed slope -1/m
        return sum(math.log(n) + s / m for s, n in pts) / len(pts) if pts else 0
    b = fit["break_size"] if fit["ok"] else 0
    lo = [p for p in fr if p[0] < b]; hi = [p for p in fr if p[0] >= b]
    a1 = icpt(lo, fit["m1"]) if fit["ok"] else 0; a2 = icpt(hi, fit["m2"]) if fit["ok"] else 0
    gp(svg + f"""set datafile separator ','
set output 'fig_3_1.svg'; set logscale y; set xlabel 'fragment size m (atoms)'; set ylabel 'cumulative number N(≥ m)'
set title '{tf['nx']} × {tf['ny']} at {tf['v_over_CL']} C_L, {100*tf['eroded_fraction']:.0f} % eroded: {tf['fragments']} fragments'
plot 'taylor_fragments.csv' u 1:2 every ::1 w p pt 7 t 'simulation', \
     (x<{b}*1.5 ? exp({a1}-x/{fit['m1'] or 1}) : 1/0) lw 2 t 'branch 1: m_1 = {fit['m1']:.3g}', \
     (x>{b}*0.5 ? exp({a2}-x/{fit['m2'] or 1}) : 1/0) lw 2 t 'branch 2: m_2 = {fit['m2']:.3g}'
""")

    # ---------------- Taylor: shortening (Fig. 3.2)
    with open(f"{res}/taylor_shortening.csv", "w") as f:
        f.write("ny,L0_over_w0,v_over_CL,L1_over_L0,t_rest,fragments\n")
        short = {}
        for ny in [107, 161, 215]:
            for v in ["0.05", "0.1", "0.15", "0.2"]:
                j = J(f"taylor_short_{ny}_{v}")
                short[(ny, v)] = j
                f.write(f"{ny},{j['slenderness']:.4g},{v},{j['L1_over_L0']:.6g},{j['t_rest']:.6g},{j['fragments']}\n")
    gp(svg + """set datafile separator ','
set output 'fig_3_2.svg'; set xlabel 'striking velocity v / C_L'; set ylabel 'L_1 / L_0'; set key right top; set yrange [0:1]
plot for [ny in '107 161 215'] 'taylor_shortening.csv' u ($1==ny+0?$3:1/0):4 every ::1 w lp pt 7 t '31 × '.ny
""")

    # ---------------- Taylor: Table 3.1 and Fig. 3.4
    book31 = {"0.1": [8.52, 8.86, 8.90, 9.01], "1.0": [9.36, 9.25, 9.70, 9.71], "3.0": [9.55, 9.52, 9.96, 10.0], "5.0": [10.5, 10.15, 10.4, 10.6]}
    sizes = ["5x67", "7x101", "13x201", "19x301"]
    table31 = {v: [J(f"taylor_c_{s}_{v}")["c_disturbance"] for s in sizes] for v in book31}
    summary["table_3_1"] = {"sizes": sizes, "simulated": table31, "book": book31}
    with open(f"{res}/taylor_table_3_1.csv", "w") as f:
        f.write("v_reduced," + ",".join(f"C_{s}" for s in sizes) + "," + ",".join(f"book_{s}" for s in sizes) + "\n")
        for v in book31: f.write(v + "," + ",".join(f"{c:.4g}" for c in table31[v]) + "," + ",".join(str(c) for c in book31[v]) + "\n")
    V_SCAN = ["0.01", "0.03", "0.06", "0.07", "0.08", "0.09", "0.12", "0.15", "0.2", "0.3", "0.45"]  # the first scan
    V_EXTRA = {"19x301": ["0.105", "0.135", "0.175", "0.25"], "25x227": ["0.105", "0.135", "0.175", "0.25"], "97x29": ["0.105", "0.135", "0.175"]}
    with open(f"{res}/taylor_disturbance.csv", "w") as f:
        f.write("shape,L0_over_w0,v_over_CL,C_over_CL,C_near_over_CL,C_mid_over_CL,C_far_over_CL,fragments\n")
        for s in ["19x301", "25x227", "97x29"]:
            for v in sorted(V_SCAN + V_EXTRA[s], key=float):
                j = J(f"taylor_s_{s}_{v}")
                f.write(f"{s},{j['slenderness']:.3g},{v},{j['c_disturbance']/CL:.5g},{j['c_near']/CL:.5g},{j['c_mid']/CL:.5g},{j['c_far']/CL:.5g},{j['fragments']}\n")
    gp(svg + """set datafile separator ','
set output 'fig_3_4a.svg'; set xlabel 'impact velocity v / C_L'; set ylabel 'disturbance velocity C / C_L (M1 → M6)'; set key left top
set arrow from 0.13, graph 0 to 0.13, graph 1 nohead dt 3 lc 'gray'
plot 'taylor_disturbance.csv' u ($2>10?$3:1/0):4 every ::1 w lp pt 7 t '19 × 301 (L0/w0 14.4)', \
     '' u ($2>5&&$2<10?$3:1/0):4 every ::1 w lp pt 5 t '25 × 227 (8.2)', '' u ($2<1?$3:1/0):4 every ::1 w lp pt 9 t '97 × 29 (0.25)', 1 dt 2 lc 'black' t 'C_L'
""")
    gp(svg + """set datafile separator ','
set output 'fig_3_4b.svg'; set xlabel 'impact velocity v / C_L'; set ylabel 'local disturbance velocity / C_L'; set key left top
plot 'taylor_disturbance.csv' u ($2>10?$3:1/0):5 every ::1 w lp pt 7 t 'M1–M2 (proximal)', '' u ($2>10?$3:1/0):6 every ::1 w lp pt 5 t 'M3–M4 (mid)', \
     '' u ($2>10?$3:1/0):7 every ::1 w lp pt 9 t 'M5–M6 (distal)', 1 dt 2 lc 'black' t 'C_L'
""")
    dist = list(csv.DictReader(open(f"{res}/taylor_disturbance.csv")))
    threshold = {}
    for s_ in ["19x301", "25x227", "97x29"]:
        vs = [r for r in dist if r["shape"] == s_]
        frag = [float(r["v_over_CL"]) for r in vs if int(r["fragments"]) > 1]
        threshold[s_] = min(frag) if frag else None
    summary["fragmentation_threshold_v_over_CL"] = threshold
    # the book's threshold is the "inflection point, which characterizes the transition from a linear to nonlinear
    # dependence" of C on v (§3.1.3): three readings of it, each from the first 11 velocities and from all of them
    def lsq(A, y):  # least squares by the normal equations (3 columns, well conditioned), Gauss–Jordan with pivoting
        n = len(A[0])
        M = [[sum(a[i] * a[j] for a in A) for j in range(n)] + [sum(a[i] * t for a, t in zip(A, y))] for i in range(n)]
        for i in range(n):
            piv = max(range(i, n), key=lambda r: abs(M[r][i])); M[i], M[piv] = M[piv], M[i]
            for r in range(n):
                if r != i:
                    fac = M[r][i] / M[i][i]
                    M[r] = [x - fac * z for x, z in zip(M[r], M[i])]
        c = [M[i][n] / M[i][i] for i in range(n)]
        return c, sum((sum(ci * ai for ci, ai in zip(c, a)) - t) ** 2 for a, t in zip(A, y))
    HINGE_STEP = 0.0025  # grid of the break velocity of the two-line fit [C_L]
    def hinge(v, C):  # continuous two-line least-squares fit C = a + s1 v + s2 max(v − b, 0); the break b
        best, b = None, v[1]
        while b <= v[-2] + 1e-12:
            c, sse = lsq([[1.0, x, max(x - b, 0.0)] for x in v], C)
            if best is None or sse < best[1]: best = (b, sse)
            b += HINGE_STEP
        return best[0]
    def slope_minimum(v, C):  # first interior minimum of the slopes between neighbouring points: concave → convex
        sl = [(C[i + 1] - C[i]) / (v[i + 1] - v[i]) for i in range(len(v) - 1)]
        mid = [0.5 * (v[i] + v[i + 1]) for i in range(len(v) - 1)]
        for i in range(1, len(sl) - 1):
            if sl[i] < sl[i - 1] and sl[i] <= sl[i + 1]: return 0.5 * (mid[i] + mid[i + 1]), sl, i
        return None, sl, None
    j_res = J("taylor_s_19x301_0.15")
    t61 = j_res["arrival"][5] - j_res["arrival"][0]
    c_res = math.sqrt(2) * j_res["dt"] / t61 * j_res["c_disturbance"] / CL  # two arrival times, each to one step
    slope_res = math.sqrt(2) * c_res / 0.015                                  # two C values 0.015 C_L apart
    thr_def = {}
    for s_ in ["19x301", "25x227", "97x29"]:
        for label, keep in (("11", set(V_SCAN)), ("all", None)):
            vs = sorted((r for r in dist if r["shape"] == s_ and (keep is None or r["v_over_CL"] in keep)), key=lambda r: float(r["v_over_CL"]))
            v = [float(r["v_over_CL"]) for r in vs]; C = [float(r["C_over_CL"]) for r in vs]
            frag = [float(r["v_over_CL"]) for r in vs if int(r["fragments"]) > 1]
            smin, sl, i_min = slope_minimum(v, C)
            thr_def[(s_, label)] = {"velocities": len(v), "first_fragments": min(frag) if frag else None, "hinge": hinge(v, C),
                                    "slope_minimum": smin, "i_min": i_min, "slopes": [round(x, 3) for x in sl]}
    summary["fragmentation_threshold_definitions"] = {f"{k[0]} ({k[1]})": d for k, d in thr_def.items()}

    # ---------------- Taylor: Maxwell–Boltzmann (Fig. 3.5)
    MB = J("taylor_mb")
    copy("taylor_mb", "maxwell_boltzmann.csv", "taylor_maxwell_boltzmann.csv")
    mbrows = rows("taylor_mb", "maxwell_boltzmann.csv")
    summary["taylor_maxwell_boltzmann"] = MB.get("maxwell_boltzmann", {})
    summary["taylor_maxwell_boltzmann"]["t_rest"] = MB["t_rest"]
    gp(svg + """set datafile separator ','
set output 'fig_3_5.svg'; set xlabel 't (t_0)'; set ylabel 'mean v_y of all atoms (r_0/t_0)'; set key right bottom
plot 'taylor_maxwell_boltzmann.csv' u 1:2 every ::1 w l lw 2 t 'mean velocity', \
     '' u 1:($9==1?$2:1/0) every ::1 w p pt 1 ps 2 lw 2 lc 'dark-green' t '+ not rejected (95 %)', \
     '' u 1:($9==0&&$4==1?$2:1/0) every ::1 w p pt 3 ps 1.5 lc 'red' t '− rejected'
""")

    # ---------------- Taylor: temperature (Figs. 3.6–3.9)
    T700, T100 = J("taylor_T700"), J("taylor_T100")
    copy("taylor_T700", "temperature.csv", "taylor_T700_temperature.csv")
    summary["taylor_temperature"] = {k: {q: v.get(q) for q in ["v_m_s", "v_over_CL", "max_field_temperature_K", "L1_over_L0", "fragments"]} for k, v in [("700", T700), ("100", T100)]}
    for k, tag in [("taylor_T100", "3_6"), ("taylor_T700", "3_7")]:
        gp(png.replace("560,760", "900,520") + f"""set datafile separator ','
set output 'fig_{tag}.png'; set multiplot layout 1,2; set size ratio -1; unset key; set palette rgb 33,13,10; set cblabel 'ΔT (K)'
set xlabel 'x / r0'; set ylabel 'y / r0'
set title 't = 0.5 L_0/C_L'; plot '{work}/{k}/field_0.csv' u 1:2:4 every ::1 w p pt 5 ps 0.5 lc palette t ''
set title 't = 1.5 L_0/C_L'; plot '{work}/{k}/field_1.csv' u 1:2:4 every ::1 w p pt 5 ps 0.5 lc palette t ''
unset multiplot
""")
    gp(svg + """set datafile separator ','
set output 'fig_3_9.svg'; set xlabel 't (ps)'; set ylabel 'T (K) at 0.2 L0 from the anvil'; set key right top
plot 'taylor_T700_temperature.csv' u 2:6 every ::1 w l lw 2 t 'R_{av} = 3 r0', '' u 2:7 every ::1 w l lw 2 t 'R_{av} = 6 r0', '' u 2:8 every ::1 w l lw 2 t 'R_{av} = 9 r0'
""")
    temp = list(csv.DictReader(open(f"{res}/taylor_T700_temperature.csv")))
    def late_mean(col):
        v = [float(r[col]) for r in temp[len(temp) // 2:]]
        return sum(v) / len(v)
    Tlate = {R: late_mean(f"T_R{R}_K") for R in ["3", "6", "9"]}
    summary["taylor_temperature"]["probe_late_mean_K"] = Tlate
    # Fig. 3.8: defect atoms (interior, coordination != 6; Defects.hpp) over the deformed lattice at the end
    # of the short 700 m/s run, and the temperature map at the same instant
    D = J("taylor_D700")
    copy("taylor_D700", "defect_counts.csv", "taylor_D700_defect_counts.csv")
    dcount = list(csv.DictReader(open(f"{res}/taylor_D700_defect_counts.csv")))
    dump_dir = f"{work}/taylor_D700/snapshots/dump"
    last_dump = sorted(f for f in os.listdir(dump_dir) if f.startswith("particles."))[-1]
    with open(f"{dump_dir}/{last_dump}") as fin, open(f"{work}/taylor_D700/atoms_end.csv", "w") as fout:
        lines = fin.read().splitlines()
        cols = lines[8].split()[2:]
        ix, iy = cols.index("x"), cols.index("y")
        fout.write("x,y\n")
        for ln in lines[9:]:
            v = ln.split()
            fout.write(f"{v[ix]},{v[iy]}\n")
    d_last, d_mid = len(dcount) - 1, len(dcount) // 2 - 1
    t_last, t_mid = float(dcount[d_last]["time_ps"]), float(dcount[d_mid]["time_ps"])
    W0 = D["W0"]
    # ---- Fig. 3.8 by Burgers circuits (M12): dislocations.csv of the short runs at 700 and 100 m/s
    ROT_OK = 20.0      # |local rotation| up to which a core's circuit is trusted [deg] (the a_k mapping wraps at 30°)
    PAIR_R = 6.0       # an opposite-b partner within this distance makes a pair [r0]
    def disl_rows(name):
        p = f"{work}/{name}/dislocations.csv"
        return [{k: (float(v) if k not in ("frame", "n1", "n2", "triangles", "circuit_bonds") else int(v)) for k, v in r.items()}
                for r in csv.DictReader(open(p))] if os.path.isfile(p) else []
    def b_angle(r): return round(math.degrees(math.atan2(r["by_lab"], r["bx_lab"]))) % 360
    def b_label(n1, n2):  # b in the lattice basis a1 = (1, 0), a2 = (1/2, √3/2)
        return " ".join(s for s in [f"{n1:+d} a1" if n1 else "", f"{n2:+d} a2" if n2 else ""] if s) or "0"
    B = {v: disl_rows(f"taylor_D{v}") for v in (700, 100)}
    copy("taylor_D700", "dislocations.csv", "taylor_D700_dislocations.csv")
    copy("taylor_D100", "defect_counts.csv", "taylor_D100_defect_counts.csv")
    DB = J("taylor_D100")
    bl = B[700]
    frames = sorted({r["frame"] for r in bl})
    first_f = frames[0] if frames else None
    first = [r for r in bl if r["frame"] == first_f]
    lastf = [r for r in bl if r["frame"] == d_last]
    ok_last = [r for r in lastf if abs(r["rotation_deg"]) <= ROT_OK]
    def side(r): return "left" if r["x"] < 0.5 * W0 else "right"
    # per side and b over all frames up to the last: which Burgers vectors, which glide directions
    def census(rs):
        out = {}
        for r in rs:
            key = (side(r), r["n1"], r["n2"])
            e = out.setdefault(key, {"count": 0, "glide": [], "angle": b_angle(r)})
            e["count"] += 1; e["glide"].append(r["glide_deg"])
        return out
    def pairs(rs):  # dislocations with an opposite-b partner within PAIR_R (mutual)
        n = 0
        for r in rs:
            n += any(q is not r and q["n1"] == -r["n1"] and q["n2"] == -r["n2"] and math.hypot(q["x"] - r["x"], q["y"] - r["y"]) <= PAIR_R for q in rs)
        return n
    cen_last = census(ok_last)
    T_EARLY = 1.2  # [ps] the young bands (before they cross in front of the nose)
    f_early = max((f for f in frames if float(dcount[f]["time_ps"]) <= T_EARLY), default=None)
    early_rows = [r for r in bl if r["frame"] == f_early and abs(r["rotation_deg"]) <= ROT_OK]
    cen_early = census(early_rows)
    pairs_early = pairs(early_rows)
    pairs_last = pairs(ok_last)
    net = {s: (sum(r["n1"] for r in ok_last if side(r) == s), sum(r["n2"] for r in ok_last if side(r) == s)) for s in ("left", "right")}
    # the leading dislocation of each corner's band: the one farthest from its corner, frame by frame, while the
    # band is young (up to 1.2 ps, before the bands meet); its speed from a straight fit of that distance against time
    def lead_speed(s, t_max=T_EARLY):
        pts = []
        for f in frames:
            rs = [r for r in bl if r["frame"] == f and side(r) == s and abs(r["rotation_deg"]) <= ROT_OK and r["time_ps"] <= t_max]
            if rs:
                q = max(rs, key=lambda r: r["corner_distance"])
                pts.append((q["time_ps"], q["corner_distance"], q["y"]))
        if len(pts) < 3: return None
        n = len(pts); mt = sum(p[0] for p in pts) / n; md_ = sum(p[1] for p in pts) / n; my = sum(p[2] for p in pts) / n
        sxx = sum((p[0] - mt) ** 2 for p in pts)
        v = sum((p[0] - mt) * (p[1] - md_) for p in pts) / sxx            # r0 / ps
        vy = sum((p[0] - mt) * (p[2] - my) for p in pts) / sxx
        to_ms = 2.8e-10 / 1e-12                                            # r0/ps → m/s (tungsten r0 = 2.8e-10 m)
        return {"points": n, "speed_m_s": v * to_ms, "vy_m_s": vy * to_ms, "t0_ps": pts[0][0], "t1_ps": pts[-1][0]}
    lead = {s: lead_speed(s) for s in ("left", "right")}
    ps_per_t0 = float(dcount[0]["time_ps"]) / float(dcount[0]["time"])
    CL_ms = D["v_m_s"] / D["v_over_CL"]
    def glide_mean(angles):  # axial mean of directions in [0°, 180°) (doubled-angle average)
        c = sum(math.cos(math.radians(2 * a)) for a in angles); s_ = sum(math.sin(math.radians(2 * a)) for a in angles)
        return math.degrees(math.atan2(s_, c)) / 2 % 180
    def census_text(cen):
        return "; ".join(f"{k[0]} {e['count']} × b = {b_label(k[1], k[2])} (at {e['angle']}°, glide {glide_mean(e['glide']):.0f}°)"
                         for k, e in sorted(cen.items(), key=lambda kv: (kv[0][0], -kv[1]["count"]))) or "none"
    front = f"taylor_s_25x227_0.15"
    C_front = J(front)["c_disturbance"] / CL if os.path.isfile(f"{work}/{front}/run.json") else float("nan")
    def lead_text(s):
        L = lead[s]
        return f"{L['speed_m_s']:.0f} m/s ({s}; its height at {L['vy_m_s']:.0f} m/s, {L['points']} frames {L['t0_ps']:.2f}–{L['t1_ps']:.2f} ps)" if L else f"– ({s}: too few frames)"
    # what the data say, checked before the page says it
    fl = {r_["x"] < 0.5 * W0: r_ for r_ in first}
    mirror_ok = (len(first) == 2 and len(fl) == 2 and  # one per side, the right b = the left b reflected (x → −x) and reversed (FS/RH)
                 math.hypot(fl[False]["bx_lab"] - fl[True]["bx_lab"], fl[False]["by_lab"] + fl[True]["by_lab"]) < 0.25)
    sides_b = {sd: {(k[1], k[2]) for k in cen_early if k[0] == sd} for sd in ("left", "right")}
    one_family = all(len(sides_b[sd]) == 1 for sd in sides_b) and pairs_early == 0
    speeds = [lead[sd]["speed_m_s"] for sd in lead if lead[sd]]
    faster = bool(speeds) and min(speeds) > CL_ms
    beyond_ct = bool(speeds) and max(speeds) > CL_ms / math.sqrt(3)
    crossed = one_family and any((r_["n1"], r_["n2"]) in sides_b["right" if side(r_) == "left" else "left"] for r_ in ok_last)
    # cores followed from frame to frame in a run with many frames (taylor_D700_track)
    TRACK_STEP = 1.5  # largest core move between neighbouring frames [r0] (frames 0.027 ps apart: 1.5 r0 ↔ 15 km/s)
    TRACK_GAP = 1     # frames a core may go unseen within a track [-]
    TRACK_MIN = 10    # frames of a track worth reporting [-]
    def follow_cores(rows):  # tracks (lists of rows) and the opposite-b pairs born together
        frames_, tracks_, births_ = sorted({r["frame"] for r in rows}), [], []
        for f in frames_:
            cur = [r for r in rows if r["frame"] == f]
            live = [t for t in tracks_ if f - t[-1]["frame"] <= 1 + TRACK_GAP]
            cand = sorted((math.hypot(c["x"] - t[-1]["x"], c["y"] - t[-1]["y"]), ti, ci) for ti, t in enumerate(live) for ci, c in enumerate(cur)
                          if (c["n1"], c["n2"]) == (t[-1]["n1"], t[-1]["n2"])
                          and math.hypot(c["x"] - t[-1]["x"], c["y"] - t[-1]["y"]) <= TRACK_STEP * (f - t[-1]["frame"]))
            took_t, took_c = set(), set()
            for _, ti, ci in cand:
                if ti in took_t or ci in took_c: continue
                live[ti].append(cur[ci]); took_t.add(ti); took_c.add(ci)
            new = [c for ci, c in enumerate(cur) if ci not in took_c]
            tracks_ += [[c] for c in new]
            births_ += [(u, w) for k, u in enumerate(new) for w in new[k + 1:]
                        if (u["n1"], u["n2"]) == (-w["n1"], -w["n2"]) and math.hypot(u["x"] - w["x"], u["y"] - w["y"]) <= PAIR_R]
        return frames_, tracks_, births_
    bt = [r for r in disl_rows("taylor_D700_track") if abs(r["rotation_deg"]) <= ROT_OK]
    trk_frames, tracks, births = follow_cores(bt)
    def track_info(t):
        a, z = t[0], t[-1]
        dt_ps = z["time_ps"] - a["time_ps"]
        dist = math.hypot(z["x"] - a["x"], z["y"] - a["y"])
        return {"side": side(a), "b": b_label(a["n1"], a["n2"]), "b_angle_deg": b_angle(a), "frames": len(t), "born_ps": a["time_ps"],
                "born_corner_distance": a["corner_distance"], "born_x": a["x"], "born_y": a["y"], "lived_ps": dt_ps,
                "speed_m_s": dist / dt_ps * r0_per_ps_to_m_s if dt_ps > 0 else 0.0}
    r0_per_ps_to_m_s = CL_ms / (CL / ps_per_t0)  # C_L = 9 r0/t0 = CL_ms m/s
    long_tracks = sorted((track_info(t) for t in tracks if len(t) >= TRACK_MIN), key=lambda d: d["born_ps"])
    dt_track = float("nan")
    if len(trk_frames) > 1:
        tt = sorted({r["time_ps"] for r in bt})
        dt_track = (tt[-1] - tt[0]) / (trk_frames[-1] - trk_frames[0])
    def track_row(d):
        return (f"{d['side']} b = {d['b']} (at {d['b_angle_deg']}°): born at {d['born_ps']:.2f} ps {d['born_corner_distance']:.1f} r0 from its corner "
                f"({d['born_x']:.1f}, {d['born_y']:.1f}), followed {d['lived_ps']:.2f} ps over {d['frames']} frames, {d['speed_m_s']:.0f} m/s")
    summary["taylor_dislocation_tracks"] = {"track_step_r0": TRACK_STEP, "gap_frames": TRACK_GAP, "min_frames": TRACK_MIN, "frame_spacing_ps": dt_track,
                                            "tracks": long_tracks, "all_tracks": len(tracks),
                                            "dipole_births": [{"time_ps": u["time_ps"], "x": 0.5 * (u["x"] + w["x"]), "y": 0.5 * (u["y"] + w["y"]),
                                                               "b": [b_label(u["n1"], u["n2"]), b_label(w["n1"], w["n2"])],
                                                               "separation_r0": math.hypot(u["x"] - w["x"], u["y"] - w["y"])} for u, w in births]}
    birth_min = min((min(u["corner_distance"], w["corner_distance"]) for u, w in births), default=float("nan"))
    tr_early = [d for d in long_tracks if d["born_ps"] <= T_EARLY]
    tr_fast = max(long_tracks, key=lambda d: d["speed_m_s"] * (d["frames"] >= 2 * TRACK_MIN), default=None)
    track_text = (f"**Followed core by core** (a second run with {J('taylor_D700_track')['defects']['frames']} frames {dt_track:.3f} ps apart; a core continues a track "
                  f"when one of the same b lies within {TRACK_STEP} r0 of it in the next frame or the one after; {len(tracks)} tracks, {len(long_tracks)} "
                  f"of ≥ {TRACK_MIN} frames).  Born by {T_EARLY} ps: " + "; ".join(track_row(d) for d in tr_early) + ".  "
                  + (f"The first core, from the {tr_early[0]['side']} corner, followed over {tr_early[0]['frames']} frames, moves at {tr_early[0]['speed_m_s']:.0f} m/s = "
                     f"{tr_early[0]['speed_m_s'] / CL_ms:.2f} C_L: one dislocation, {'faster than C_L of the unstrained crystal' if tr_early[0]['speed_m_s'] > CL_ms else 'below C_L'} "
                     f"(the compressed crystal behind the front is stiffer: the front runs at {C_front:.2f} C_L; Gumbsch & Gao 1999 found "
                     f"such transonic and supersonic dislocations in tungsten where they are born at a stress concentration).  " if tr_early else "")
                  + (f"Opposite-b pairs born together (two new cores in one frame, ≤ {PAIR_R:.0f} r0 apart): {len(births)}, the first at "
                     f"{births[0][0]['time_ps']:.2f} ps at ({0.5 * (births[0][0]['x'] + births[0][1]['x']):.1f}, {0.5 * (births[0][0]['y'] + births[0][1]['y']):.1f}) r0, "
                     f"{min(births[0][0]['corner_distance'], births[0][1]['corner_distance']):.0f} r0 from the nearer corner; all of them {birth_min:.0f} r0 or more from the corners"
                     + (": the dipoles are born away from the corners, not at them." if birth_min > PAIR_R else ".") if births else "No opposite-b pair is born together.") + "\n") if long_tracks else ""
    book_text = ("So the book's picture holds for the first picosecond — slip from the two corners along the close-packed planes — but\n"
                 "what leaves each corner is a row of like-signed dislocations on one ±60° plane (each corner's b balanced by the surface\n"
                 "step it leaves, not by a partner), one corner the mirror of the other.  We read the book's \"two pairs\" as these\n"
                 "(two corners, one plane each, like-signed); pairs of opposite b are born only later and away from the corners" + (
                     f" (from {births[0][0]['time_ps']:.2f} ps)" if births else "") + (", and more where the bands cross." if crossed else ".")
                 ) if one_family and mirror_ok else "The early cores are not one like-signed family per corner, the two corners mirrored (see the census above)."
    early_text = (f"**Up to {float(dcount[f_early]['time_ps']):.1f} ps** (the young bands): {census_text(cen_early)}; {pairs_early} of the {len(early_rows)} "
                  f"have an opposite-b partner within {PAIR_R:.0f} r0.  The farthest core of each band from its corner (frame by frame, "
                  f"not necessarily the same core) moves away from the corner at {lead_text('left')} and {lead_text('right')}: {'faster' if faster else 'not all faster'} than C_L = {CL_ms:.0f} m/s; "
                  f"the compressive front runs at C = {C_front:.2f} C_L = {C_front * CL_ms:.0f} m/s (this bar at 0.15 C_L, Fig. 3.4).  " + (
                  f"Elasticity bounds steady subsonic glide by C_T = C_L/√3 = {CL_ms / math.sqrt(3):.0f} m/s; whether one core moves this fast "
                  f"or new ones appear farther along the plane, the next paragraph tells from frames {dt_track:.3f} ps apart." if beyond_ct else "") + "\n") if f_early is not None else ""
    dc700 = list(csv.DictReader(open(f"{work}/taylor_D700/defect_counts.csv")))
    dc100 = list(csv.DictReader(open(f"{work}/taylor_D100/defect_counts.csv")))
    max_d100 = max(int(r["dislocations"]) for r in dc100); max_a100 = max(int(r["defects"]) for r in dc100)
    max_rot100 = max(float(r["max_rotation_deg"]) for r in dc100)
    full = {v: J(f"taylor_T{v}").get("defects") for v in (700, 100)}
    summary["taylor_dislocations"] = {
        "rotation_ok_deg": ROT_OK, "pair_radius_r0": PAIR_R,
        "counts_700": [int(r["dislocations"]) for r in dc700], "times_ps": [float(r["time_ps"]) for r in dc700],
        "first": [{k: r[k] for k in ("time_ps", "x", "y", "n1", "n2", "glide_deg", "corner_distance", "rotation_deg")} for r in first],
        "last_frame": {"all": len(lastf), "trusted": len(ok_last), "with_opposite_partner": pairs_last, "net_b_left": net["left"], "net_b_right": net["right"]},
        "early_frame": {"time_ps": float(dcount[f_early]["time_ps"]) if f_early is not None else None, "trusted": len(early_rows), "with_opposite_partner": pairs_early,
                        "census": {f"{k[0]} {b_label(k[1], k[2])}": {"count": e["count"], "b_angle_deg": e["angle"], "glide_mean_deg": glide_mean(e["glide"])} for k, e in sorted(cen_early.items())}},
        "census_last": {f"{k[0]} {b_label(k[1], k[2])}": {"count": e["count"], "b_angle_deg": e["angle"], "glide_mean_deg": glide_mean(e["glide"])} for k, e in sorted(cen_last.items())},
        "lead": lead, "max_dislocations_100": max_d100, "max_defect_atoms_100": max_a100, "max_rotation_100_deg": max_rot100,
        "full_runs": {str(v): (full[v] or {}).get("dislocations") for v in full}}
    # where the first defects sit (the frame of the first dislocations): their largest distance to the nearer
    # side of the initial bar (x = 0 or W0) and from the anvil
    drows = list(csv.DictReader(open(f"{work}/taylor_D700/defects.csv")))
    early_f = first_f if first_f is not None else 1
    t_early = float(dcount[early_f]["time_ps"])
    early = [r for r in drows if r["frame"] == str(early_f)]
    early_side = max((min(abs(float(r["x"])), abs(float(r["x"]) - W0)) for r in early), default=float("nan"))
    early_y = max((float(r["y"]) for r in early), default=float("nan"))
    # Fig. 3.8b: is it hotter where the defects are?  Map points within 2 r0 of a defect atom of the last
    # frame against the other map points (both below y = 1.2 W0)
    last = [(float(r["x"]), float(r["y"])) for r in drows if r["frame"] == str(len(dcount) - 1)]
    near_T, far_T = [], []
    for r in csv.DictReader(open(f"{work}/taylor_D700/field_0.csv")):
        x, y, T = float(r["x"]), float(r["y"]), float(r["T_K"])
        if y > 1.2 * W0: continue
        (near_T if any((x - a) ** 2 + (y - b) ** 2 <= 4.0 for a, b in last) else far_T).append(T)
    T_near = sum(near_T) / len(near_T) if near_T else float("nan")
    T_far = sum(far_T) / len(far_T) if far_T else float("nan")
    ARROW, ARROW_T = 4.0, 3.0  # arrow length per r0 of b in the pictures [-]
    with open(f"{work}/taylor_D700/disl_last.csv", "w") as f:
        f.write("x,y,dx,dy\n" + "".join(f"{r['x']},{r['y']},{ARROW * r['bx_lab']},{ARROW * r['by_lab']}\n" for r in ok_last))
    with open(f"{work}/taylor_D700/disl_all.csv", "w") as f:
        f.write("x,y,dx,dy,t\n" + "".join(f"{r['x']},{r['y']},{ARROW_T * r['bx_lab']},{ARROW_T * r['by_lab']},{r['time_ps']}\n"
                                         for r in bl if abs(r["rotation_deg"]) <= ROT_OK))
    with open(f"{work}/taylor_D700/corners.csv", "w") as f:
        nose_y = 1.01  # LjTests.cpp: the nose row at y = r0 + kWallClearance (0.01 r0); its corner atoms at x = 0 and nx − 1 = W0 − 1/2
        f.write(f"x,y\n0,{nose_y}\n{W0 - 0.5},{nose_y}\n")
    summary["taylor_defects"] = {"v_m_s": D.get("v_m_s"), "cutoff": D["defects"]["cutoff"], "times_ps": [float(r["time_ps"]) for r in dcount],
                                 "counts": D["defects"]["counts"], "atoms": D["atoms"], "T_near_defects_K": T_near, "T_elsewhere_K": T_far}
    gp(png.replace("560,760", "1000,520") + f"""set datafile separator ','
set output 'fig_3_8.png'; set multiplot layout 1,2; set size ratio -1; set xrange [{-0.4 * W0}:{1.4 * W0}]; set yrange [0:{1.2 * W0}]
set xlabel 'x / r0'; set ylabel 'y / r0 (anvil at y = 0)'; set key top right opaque
set title '(a) lattice at {t_last:.1f} ps and its defect atoms'
plot '{work}/taylor_D700/atoms_end.csv' u 1:2 every ::1 w p pt 7 ps 0.35 lc rgb '#aaaaaa' t '', \
     '{work}/taylor_D700/defects.csv' u ($1=={d_last}?$5:1/0):6 every ::1 w p pt 7 ps 0.8 lc rgb 'red' t '{t_last:.1f} ps', \
     '' u ($1=={d_mid}?$5:1/0):6 every ::1 w p pt 6 ps 0.8 lc rgb 'blue' t '{t_mid:.1f} ps', \
     '{work}/taylor_D700/disl_last.csv' u 1:2:3:4 every ::1 w vectors head filled size 1,20 lw 2 lc rgb 'black' t 'b (×{ARROW:.0f}) of its dislocations'
set title '(b) temperature (R_{{av}} = 3 r0) at {t_last:.1f} ps'; set palette rgb 33,13,10; set cblabel 'ΔT (K)'; unset key
plot '{work}/taylor_D700/field_0.csv' u 1:2:4 every ::1 w p pt 5 ps 0.9 lc palette t '', \
     '{work}/taylor_D700/disl_last.csv' u 1:2 every ::1 w p pt 6 ps 1.2 lw 2 lc rgb 'black' t ''
unset multiplot
""")
    gp(svg.replace("720,480", "720,640") + f"""set datafile separator ','
set output 'fig_3_8_track.svg'; set size ratio -1; set xrange [{-0.2 * W0}:{1.2 * W0}]; set yrange [0:{1.3 * W0}]
set xlabel 'x / r0'; set ylabel 'y / r0 (anvil at y = 0)'; set cblabel 'time (ps)'; set palette rgb 33,13,10; set key top right opaque
set title 'Fig. 3.8: dislocation cores (Burgers circuits, |φ| ≤ {ROT_OK:.0f}°) at {len(dcount)} frames to {t_last:.1f} ps, b × {ARROW_T:.0f}'
plot '{work}/taylor_D700/disl_all.csv' u 1:2:3:4:5 every ::1 w vectors nohead lw 1.5 lc palette t '', \
     '' u 1:2:5 every ::1 w p pt 7 ps 0.6 lc palette t 'core', \
     '{work}/taylor_D700/corners.csv' u 1:2 every ::1 w p pt 4 ps 2 lw 2 lc rgb 'black' t 'nose corners at t = 0'
""")

    # ---------------- planar impact
    P = {k: J(k) for k in ["plate_700", "plate_100", "plate_1500", "plate_thin", "plate_cut25", "plate_thinflyer", "plate_w51", "plate_w101", "plate_w151", "plate_w201",
                           "plate_thin_w77", "plate_thin_old"]}
    for k in P:
        copy(k, "stress.csv", f"{k}_stress.csv"); copy(k, "damage_profile.csv", f"{k}_damage_profile.csv")
    summary["plate_impact"] = {k: {q: v[q] for q in ["flyer", "target", "atoms", "v_m_s", "v_over_CL", "peak_sigma_y_GPa", "p_m_GPa", "shock_velocity_m_s",
                                                    "gauge_depth", "spall_depth_from_free_surface", "spall_bond_loss", "flyer_thickness", "target_thickness"]}
                               for k, v in P.items()}
    gp(svg + """set datafile separator ','
set output 'fig_3_11.svg'; set xlabel 't (ps)'; set ylabel 'σ_y at P3 (GPa, tension +)'; set key right top
plot 'plate_100_stress.csv' u 2:5 every ::1 w l lw 2 t '100 m/s (a: low velocity)', 'plate_700_stress.csv' u 2:5 every ::1 w l lw 2 t '700 m/s (b: high velocity)'
""")
    gp(svg + """set datafile separator ','
set output 'fig_3_11_all.svg'; set xlabel 't (ps)'; set ylabel 'σ_y (GPa, tension +)'; set key right top
plot for [k=1:5] 'plate_700_stress.csv' u 2:(column(k+2)) every ::1 w l lw 2 t 'P'.k
""")
    gp(svg + """set datafile separator ','
set output 'fig_3_15.svg'; set xlabel 't (ps)'; set ylabel 'σ_y (GPa, tension +)'; set key right bottom
plot for [k=1:5] 'plate_thin_stress.csv' u 2:(column(k+2)) every ::1 w l lw (k==1?3:1.5) t 'P'.k
""")
    gp(svg + """set datafile separator ','
set output 'fig_3_14_profile.svg'; set xlabel 'depth from the target free surface / r0'; set ylabel 'lost bonds (fraction)'; set key right top
set xrange [0:40]
plot 'plate_thin_damage_profile.csv' u 1:2 every ::1 w l lw 2 t '(b) 731 × 7 → 731 × 75 at 900 m/s (h_f 5.2 r0)', 'plate_700_damage_profile.csv' u 1:2 every ::1 w l lw 2 t '(a) 351 × 21 → 351 × 41 at 700 m/s (h_f 17.3 r0)', \
     'plate_w51_damage_profile.csv' u 1:2 every ::1 w l lw 2 t '(a) 51 wide', 'plate_thin_old_damage_profile.csv' u 1:2 every ::1 w l lw 2 t '(b) as read before: 77 × 31 → 77 × 757'
""")

    for k in P:
        st = rows(k, "stress.csv")
        summary["plate_impact"][k]["max_tension_GPa"] = max(float(r[f"P{g}_sigma_y_GPa"]) for r in st for g in range(1, 6))
    json.dump(summary, open(f"{res}/summary.json", "w"), indent=1, sort_keys=True)

    # ---------------- the page
    def tbl(header, body):
        s = "| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n"
        for r in body: s += "| " + " | ".join(str(c) for c in r) + " |\n"
        return s
    cs = summary["concrete"]
    CRACK_BAND = 0.2  # a single crack: 80 % of the breaks within this fraction of h_t [-]
    def localized(v): return v["damaged_band_fraction"] <= CRACK_BAND
    def crack_text(v):
        b = v["damaged_band_fraction"]
        return (f"the breaks localize (80 % of them in {100*b:.0f} % of h_t)" if localized(v)
                else f"no single spall crack appears (80 % of the breaks spread over {100*b:.0f} % of h_t)")
    pl = summary["plate_impact"]
    EPS_SCAN = ["concrete_low_epscr1", "concrete_low_epscr0.0125", "concrete_low_epscr0.015", "concrete_low_epscr0.02", "concrete_low_epscr0.03", "concrete_low_epscr0.04"]
    def spall(v):
        d, h = v["spall_depth_from_free_surface"], v["flyer_thickness"]
        return (f"a spall plane {d:.1f} r0 below the free surface ({d/h:.2f} h_f, bond loss {100*v['spall_bond_loss']:.0f} %)" if d > 0
                else "no spall plane (no target row loses 25 % of its bonds)")
    # ρ of the 2D → 3D conversion (md/Units.hpp: one r0 of thickness): m / ((√3/2) r0² · r0), tungsten preset (§3.1.4)
    RHO_2D = 3e-25 / (math.sqrt(3) / 2 * 2.8e-10 ** 3)
    page = f"""# Results: the tests of the monograph on the lattice engine

Regenerated by `scripts/results-md` (this page, `docs/results/md/*.csv|svg|png`, `summary.json`; the time series
behind Figs. D1, 3.11–3.15, `*_history.csv` and `*_stress.csv`, are not committed: the script regenerates them in `out/studies/md/`);
the {len([d for d in os.listdir(work) if os.path.isfile(f"{work}/{d}/run.json")])} runs took {runs_wall:.0f} s of wall time in all on this machine (2 cores shared with other jobs, one run at a time, under `nice`){' — QUICK smoke-test sizes, not the book sizes' if quick else ''}.
Scenes: `scenes/taylor_*.toml`, `scenes/plate_impact_*.toml`, `scenes/concrete_impact_*.toml`,
`scenes/elastic_transition_*.toml` (keys: docs/scenes/md_experiments.md); equations and measurement
rules: docs/equations/md_experiments.md.  LJ runs: reduced units ε = r0 = m = 1, nearest-neighbour
cutoff 1.5 r0 (the book's "first-nearest neighbors approximation"; exact C_L = 9), velocity Verlet,
δt = 0.005; tungsten preset m = 3e-25 kg, r0 = 2.8e-10 m, ε = 8e-20 J → C_L = 4648 m/s, ε/k_B = 5794 K,
ε/r0³ = 3.644 GPa.  The lattice runs (concrete, Appendix D): k̄ = 50, C_L = 7.5.

## Appendix D — short-time to long-time elastic transition (Fig. D1)

Natural tension set-up (only the end rows driven at ±ε̇ L/2, lateral −ν ε̇ x with ν = 1/3; elastic,
ε̇* = 1e-4), 41 × 121 particles, 100 t0 with t0 = 2π l_c/C_L = {d1['d1_ideal']['t0']:.4g}.
E_st: slope of σ_y/ε̇ over t ≤ t0/2; E_lt: slope over t ≥ 10 t0 (averages over the wave reflections);
ν_lt: mean −ε_x/ε_y over t ≥ 10 t0; transition: the running slope (windows t0/2) crosses (E_st+E_lt)/2.

{tbl(["lattice", "E_st", "E_lt", "ν_lt", "t_transition / t0"],
     [[f"{'ideal' if v['alpha_l']==1 else 'α_l = ' + str(v['alpha_l']) + ', β_l = ' + str(v['beta_l'])}, {v['nx']} × {v['ny']}", f3(v['E_st']), f3(v['E_lt']), f3(v['nu_lt']), f3(v['t_transition_over_t0'])]
      for v in summary['appendix_d'].values()])}

Reference (ideal lattice): C11^(ε) = 3√3/4 k̄ = 64.95 (short time, lateral inertia), E^(ε) = (8/9) C11 = 57.74
(long time, A9; the book's ρC_L² value 57.7), ν^(ε) = 1/3.  Measured: ideal E_st/C11 = {d1['d1_ideal']['E_st']/64.952:.3f},
E_lt/E^(ε) = {d1['d1_ideal']['E_lt']/57.735:.3f}, ν_lt = {d1['d1_ideal']['nu_lt']:.3f}.  Strong geometric disorder
(α_l = 0.02) lowers ν_lt to {d1['d1_strong']['nu_lt']:.3f} (book: "settles at 1/4"; we get 1/3 → {d1['d1_strong']['nu_lt']:.3f}, part of
the way); α_l = 0.4 gives ν_lt = {d1['d1_moderate']['nu_lt']:.3f}, {100*(1-d1['d1_moderate']['nu_lt']*3):.1f} % below 1/3 (book: ≈ 5 %).
The transition is gradual, not a step: the running slope falls from C11 over one to a few t0
(t_transition = {f3(d1['d1_ideal']['t_transition_over_t0'])} t0 for 41 wide, {f3(d1['d1_ideal_narrow']['t_transition_over_t0'])} t0 for 21 wide; the book: t ≈ t0,
independent of size — our crossing time moves with the width, E_st and E_lt do not).

![Fig. D1a](md/fig_D1a.svg) ![Fig. D1b](md/fig_D1b.svg)

## §3.2 particle-dynamics "concrete" plate impact (Figs. 3.16–3.17)

Flyer 81 × 79 and target 81 × 157 particles (≈ 19 000), Hookean links, k̄ = 50, α_l = 0.2, β_l = 0.6,
centre of mass at rest (v_f = v_P M_t/M, v_t = −v_P M_f/M, ≈ 2v_P/3 and −v_P/3); aggregates: overlapping
discs r ∈ [3, 8] l_c until the area fraction reaches 0.5 (measured {cs['concrete_low']['aggregate_area_fraction']:.3f}),
links inside an aggregate k_a = 4 k (the book's ratio is garbled as "kka 14=": we read k_a = 4 k̄ — see
docs/equations/md_experiments.md P2 for why).  Lateral boundary: periodic, as the book (period 81 λ̄: the row ends linked
across the seam, the minimum image for every pair; docs/equations/lattice_periodic.md PB1–PB5); the rows marked
"mirror" rerun 0.04 C_L with the mirror planes that stood in for it before (rollers: the outermost particle of each row
keeps its x, P3).
Run 3 target transits (h_t/C_L); final momentum |Σ m v_y| ≤ {max(abs(v['momentum_y']) for v in cs.values()):.2g} (initial kinetic energy {cs['concrete_low']['kinetic0']:.3g}).

{tbl(["lateral", "ε_cr", "v_P / C_L", "v_P/(2 C_L ε_cr)", "broken links", "broken / all", "in matrix or interface", "most damaged depth / h_f", "thickness holding 80 % of the breaks", "transected", "scab / h_f"],
     [["periodic" if v['periodic_x'] else ("mirror" if v['rollers'] else "free"), f"{v['eps_cr']*100:g} %", v['v_over_CL'], f"{v['strain_ratio']:.2g}", v['broken_links'], f"{100*v['damage']:.3g} %", f"{100*v['broken_in_matrix_fraction']:.3g} %",
       f"{v['peak_damage_depth']/v['flyer_thickness']:.2f}", f"{100*v['damaged_band_fraction']:.0f} % of h_t", "yes" if v['transected'] else "no",
       f"{v['scab_thickness']/v['flyer_thickness']:.2f}"] for v in cs.values()])}

"Transected": no path of intact links through the target from its free surface to its impact face; "scab": the
target particles still joined to the free surface, as a thickness (P5).  A spall crack transects the target and
leaves a scab of about h_f; a crushed target is transected with a thin scab.

**What this shows, honestly:** with the book's ε_cr = 0.1 % and the book's periodic sides both book velocities crush
the target (≈ {100*cs['concrete_low']['damage']:.0f} % and {100*cs['concrete_high']['damage']:.0f} % of the links break); {crack_text(cs['concrete_low'])} at 0.04 C_L.  The mirror planes gave
{100*cs['concrete_low_rollers']['damage']:.1f} % against {100*cs['concrete_low']['damage']:.1f} % periodic ({cs['concrete_low']['broken_links'] - cs['concrete_low_rollers']['broken_links']:+d} links){": the lateral boundary was not what kept the single spall crack away" if not localized(cs['concrete_low']) and not localized(cs['concrete_low_rollers']) else ""}.  The compressive pulse strain is v_P/(2 C_L) = 0.02 at 0.04 C_L, i.e. 20 ε_cr, and the
disordered lattice stretches links by a fraction of that already in compression.  At 0.003 C_L (1.5 ε_cr)
{100*cs['concrete_v0.003']['damage']:.0f} % break, the most damaged depth {cs['concrete_v0.003']['peak_damage_depth']/cs['concrete_v0.003']['flyer_thickness']:.2f} h_f from the free surface (the impact face is at {cs['concrete_v0.003']['target_thickness']/cs['concrete_v0.003']['flyer_thickness']:.2f} h_f), 80 % of them in {100*cs['concrete_v0.003']['damaged_band_fraction']:.0f} % of h_t.  With ε_cr = 1 % (ten times the printed value) at 0.04 C_L
{100*cs['concrete_low_epscr1']['damage']:.0f} % of the links break, mostly in the matrix ({100*cs['concrete_low_epscr1']['broken_in_matrix_fraction']:.0f} %); the damage peaks {cs['concrete_low_epscr1']['peak_damage_depth']/cs['concrete_low_epscr1']['flyer_thickness']:.2f} h_f
from the free surface (h_f = {cs['concrete_low_epscr1']['flyer_thickness']:.0f} l_c: the spall plane of the 1D theory is at 1 h_f) and {crack_text(cs['concrete_low_epscr1'])}
(mirror planes: peak at {cs['concrete_low_epscr1_rollers']['peak_damage_depth']/cs['concrete_low_epscr1_rollers']['flyer_thickness']:.2f} h_f, 80 % of the breaks in {100*cs['concrete_low_epscr1_rollers']['damaged_band_fraction']:.0f} % of h_t); at 0.24 C_L {100*cs['concrete_high_epscr1']['damage']:.0f} % break (crushing).
{"So the book's single spall crack at 0.04 C_L does not appear at the printed ε_cr = 0.1 %, with periodic sides as without." if not localized(cs['concrete_low']) else "So at the printed ε_cr = 0.1 % the breaks of 0.04 C_L localize, as the book's single spall crack."}

**Looking for the book's picture** (one realization per row). The links are Hookean, so what counts is the ratio of the pulse strain
v_P/(2 C_L) to ε_cr (column 4), approached here from both ends:

- At 0.04 C_L with ε_cr = 1 … 4 % (ratio 2 … 0.5) the damage peaks at {", ".join(f"{cs[k]['peak_damage_depth']/cs[k]['flyer_thickness']:.2f}" for k in EPS_SCAN)} h_f
  from the free surface (ε_cr = {", ".join(f"{100*cs[k]['eps_cr']:g}" for k in EPS_SCAN)} %): the spall plane of the 1D theory, at h_f.
  Transected: {", ".join("yes" if cs[k]['transected'] else "no" for k in EPS_SCAN)}; broken {", ".join(f"{100*cs[k]['damage']:.1f}" for k in EPS_SCAN)} % of the links.
  At 1 % the crack cuts through and leaves a scab {cs['concrete_low_epscr1']['scab_thickness']/cs['concrete_low_epscr1']['flyer_thickness']:.2f} h_f thick — the book's spall — but with
  {100*cs['concrete_low_epscr1']['damage']:.0f} % of the links broken over {100*cs['concrete_low_epscr1']['damaged_band_fraction']:.0f} % of h_t, and the mirror-plane variant of the same run does not cut through;
  from 1.25 % up the breaks gather at the spall plane ({100*cs['concrete_low_epscr0.03']['damage']:.1f} % of the links at 3 %, picture below) but the branched
  crack stops inside the target (scab ≈ h_t).  So our model gives either a transecting crack with damage spread
  through the target, or a localized crack that does not cut through; the book's picture, one crack across the
  target and little else, lies between the two and we do not reproduce it at any ε_cr tried.
  The 0.24 C_L run at ε_cr = 3 % (ratio {cs['concrete_high_epscr0.03']['strain_ratio']:.2g}) breaks {100*cs['concrete_high_epscr0.03']['damage']:.0f} % of the links over {100*cs['concrete_high_epscr0.03']['damaged_band_fraction']:.0f} % of h_t with
  the aggregates left whole: the distributed crushing of Fig. 3.17b.
- At the printed ε_cr = 0.1 % the same ratios need v_P = 0.001–0.002 C_L (ratio {cs['concrete_v0.001']['strain_ratio']:.2g}, {cs['concrete_v0.002']['strain_ratio']:.2g}).  There the breaks
  localize ({100*cs['concrete_v0.001']['damaged_band_fraction']:.0f} % and {100*cs['concrete_v0.002']['damaged_band_fraction']:.0f} % of h_t), but at {cs['concrete_v0.002']['peak_damage_depth']/cs['concrete_v0.002']['flyer_thickness']:.2f} h_f, on the impact face: the run is not scale-free.  Our reading, not tested: the faces
  of the disordered plates (α_l = 0.2) are rough on the scale of λ̄ and contacts engage at a fixed distance
  (λ0 or λ̄, L12 of docs/equations/lattice.md), so a pulse whose displacements are small against that roughness loads a few asperities first.
- So no velocity at the printed ε_cr gives the book's spall crack at h_f in our model; ε_cr ≥ 1 % puts the damage
  at the spall plane at the printed velocities.  The text prints ε_cr = 0.1 % for this model and for the cavity
  model alike; we keep it in the scenes (`--set lattice.eps_cr=0.01` or `0.03` gives the runs above) and we do
  not know which of the printed numbers the run behind Fig. 3.17 used.

![Fig. 3.16b](md/fig_3_16b.png) ![Fig. 3.17a](md/fig_3_17a.png) ![Fig. 3.17b](md/fig_3_17b.png)

ε_cr = 1 %: ![Fig. 3.17a, eps_cr 1 %](md/fig_3_17a_epscr1.png) ![Fig. 3.17b, eps_cr 1 %](md/fig_3_17b_epscr1.png)

ε_cr = 3 %: ![Fig. 3.17a, eps_cr 3 %](md/fig_3_17a_epscr3.png) ![Fig. 3.17b, eps_cr 3 %](md/fig_3_17b_epscr3.png) — ε_cr = 0.1 % at 0.002 C_L: ![Fig. 3.17a at 0.002 C_L](md/fig_3_17a_v0.002.png)

![damage profiles](md/fig_3_17_profiles.svg)

## §3.1 Taylor test (LJ, rigid anvil)

The anvil is a rigid frictionless wall (repulsive LJ branch in the distance to the wall, no adhesion).

### Fig. 3.1 — fragment sizes at v = 0.22 C_L, 19 × 301

Stopped when {100*tf['eroded_fraction']:.0f} % of the atoms left the largest fragment (Fig. 3.1c: "≈ 20 % eroded");
fragments: connected components of pairs closer than 1.5 r0.  {tf['fragments']} fragments, largest {tf['largest_fragment']} atoms.
Two-branch fit of log N(≥m) (Holian–Grady bilinear exponential): m_1 = {fit['m1']:.3g}, m_2 = {fit['m2']:.3g} atoms,
break at m = {fit['break_size']:.0f}; rms residual of log N {fit['rms_log']:.3f} against {fit['rms_log_single']:.3f} for one exponential
— the bilinear form fits {'better, as in the book' if fit['rms_log'] < fit['rms_log_single'] else 'no better than one exponential'}.  Energy drift {tf['energy_drift']:.1e}.

![Fig. 3.1](md/fig_3_1.svg)

### Fig. 3.2 — relative shortening

Stopped when the mean v_y of all atoms reaches 0 (the book's "comes to rest"); L1 = length of the largest fragment.

{tbl(["v / C_L", "31 × 107 (L0/w0 3.0)", "31 × 161 (4.6)", "31 × 215 (6.2)"],
     [[v] + [f"{short[(ny, v)]['L1_over_L0']:.3f}" for ny in (107, 161, 215)] for v in ["0.05", "0.1", "0.15", "0.2"]])}

Largest spread between the three slendernesses at one velocity: {max(max(short[(ny, v)]['L1_over_L0'] for ny in (107,161,215)) - min(short[(ny, v)]['L1_over_L0'] for ny in (107,161,215)) for v in ['0.05','0.1','0.15','0.2']):.3f}
(the book: L1/L0 independent of the slenderness).

![Fig. 3.2](md/fig_3_2.svg)

### Table 3.1 — disturbance velocity, size convergence (exact C_L = 9.0)

Signal at a gauge (atoms within 2 r0 of an axis point, M1 at 0.1 L0 from the nose, M6 at 0.9 L0): its mean
v_y has changed by 1 % of v; C = (M6 − M1 distance)/(t6 − t1).  Simulated (book in brackets):

{tbl(["v (r0/t0)"] + sizes, [[v] + [f"{table31[v][k]:.3g} ({book31[v][k]})" for k in range(4)] for v in book31])}

Smallest bar at v = 0.1: error {100*abs(table31['0.1'][0]-9)/9:.1f} % (book: "within 5 %"); 19 × 301: {table31['0.1'][3]:.3g}.

### Fig. 3.4 — disturbance velocity against impact velocity; fragmentation threshold

{len(dist)} runs: 19 × 301 (L0/w0 14.4), 25 × 227 (8.2), 97 × 29 (0.25; the plate-like "projectile"), 11 velocities each
and {len(V_EXTRA['19x301'])}, {len(V_EXTRA['25x227'])}, {len(V_EXTRA['97x29'])} more around the book's threshold (the book: 27 combinations).

{tbl(["v / C_L"] + ["C/C_L 19×301", "fragments", "C/C_L 25×227", "fragments", "C/C_L 97×29", "fragments"],
     [[v] + sum([next(([f"{float(r['C_over_CL']):.3f}", r['fragments']] for r in dist if r['shape'] == s and r['v_over_CL'] == v), ["–", "–"])
                 for s in ['19x301', '25x227', '97x29']], [])
      for v in sorted(set(V_SCAN).union(*V_EXTRA.values()), key=float)])}

The "fragments" column counts the pieces (connected within 1.5 r0) at 2 L0/C_L.  The book places the
fragmentation threshold at the "inflection point, which characterizes the transition from a linear to
nonlinear dependence" of C on v, at v ≈ 0.13 C_L for all slendernesses (grey line in Fig. 3.4a).  How we locate
it decides the number; three readings, each from the first 11 velocities and from all of them:

{tbl(["reading", "19×301 (11)", "19×301 (all)", "25×227 (11)", "25×227 (all)", "97×29 (11)", "97×29 (all)"],
     [[name] + [f3(thr_def[(s_, lab)][key]) for s_ in ["19x301", "25x227", "97x29"] for lab in ("11", "all")]
      for name, key in (("first velocity with more than one piece", "first_fragments"),
                        ("break of a continuous two-line fit of C(v) over the whole scan", "hinge"),
                        ("inflection: first minimum of the slope between neighbouring points (concave → convex)", "slope_minimum"))])}

Slopes dC/dv between neighbouring points (all velocities), 19×301: {", ".join(f"{x:.2f}" for x in thr_def[("19x301", "all")]["slopes"])};
25×227: {", ".join(f"{x:.2f}" for x in thr_def[("25x227", "all")]["slopes"])}.
Read precisely: C(v) of the bars is not linear and then bent, it is concave from the start (the slope falls
from v = 0.01 on), so "the end of the linear part" has no sharp place: a two-line fit puts its break anywhere
from {f3(min(thr_def[(k, 'all')]['hinge'] for k in ['19x301', '25x227']))} to {f3(max(thr_def[(k, 'all')]['hinge'] for k in ['19x301', '25x227']))} C_L depending on the bar (and on the range fitted).  The first fragments
appear at {f3(thr_def[('19x301', 'all')]['first_fragments'])} and {f3(thr_def[('25x227', 'all')]['first_fragments'])} C_L (19 × 301, 25 × 227).  A true inflection — the
slope stops falling and rises again while the fragments multiply, before C saturates — sits at
{f3(thr_def[('19x301', 'all')]['slope_minimum'])} C_L (19 × 301) and {f3(thr_def[('25x227', 'all')]['slope_minimum'])} C_L (25 × 227) with all velocities
({f3(thr_def[('19x301', '11')]['slope_minimum'])} and {f3(thr_def[('25x227', '11')]['slope_minimum'])} from the first 11, whose spacing there is 0.03–0.05 C_L; 0.015 C_L with all): this reading is
the one near the book's ≈ 0.13 C_L for both slendernesses ({", ".join(f"{thr_def[(k, 'all')]['slope_minimum'] - 0.13:+.3f}" for k in ['19x301', '25x227'])} C_L off).  So the gap
between the first fragments and the book's 0.13 C_L is one of definition: the bars begin to fragment at the first
reading, and the inflection of C(v) — what the book's words describe — comes {f3(thr_def[('19x301', 'all')]['slope_minimum'] - thr_def[('19x301', 'all')]['first_fragments'])} and {f3(thr_def[('25x227', 'all')]['slope_minimum'] - thr_def[('25x227', 'all')]['first_fragments'])} C_L later.
The timing alone resolves C to {c_res:.1e} C_L (arrival times to δt = {j_res['dt']} t0 over t6 − t1 = {t61:.1f} t0, 19 × 301 at 0.15 C_L), so a slope
between points 0.015 C_L apart is good to about ±{slope_res:.2f}: the rise after the minimum, {" and ".join(f"{thr_def[(k, 'all')]['slopes'][thr_def[(k, 'all')]['i_min']]:.2f} → {thr_def[(k, 'all')]['slopes'][thr_def[(k, 'all')]['i_min'] + 1]:.2f} ({k})" for k in ['19x301', '25x227'] if thr_def[(k, 'all')]['i_min'] is not None)},
is {"well above" if all(thr_def[(k, 'all')]['i_min'] is not None and thr_def[(k, 'all')]['slopes'][thr_def[(k, 'all')]['i_min'] + 1] - thr_def[(k, 'all')]['slopes'][thr_def[(k, 'all')]['i_min']] > 3 * slope_res for k in ['19x301', '25x227']) else "not clearly above"} that; the noise of the 1 % arrival criterion itself is not in this estimate.
The plate-like 97 × 29 keeps rising (confinement, as the book explains) and fragments only from {f3(threshold['97x29'])} C_L; its
slopes (all velocities: {", ".join(f"{x:.2f}" for x in thr_def[("97x29", "all")]["slopes"])}) have their first minimum at
{f3(thr_def[('97x29', 'all')]['slope_minimum'])} C_L, before any fragment: for the plate the readings disagree and none gives 0.13.

![Fig. 3.4a](md/fig_3_4a.svg) ![Fig. 3.4b](md/fig_3_4b.svg)

### Fig. 3.5 — Maxwell–Boltzmann test in the proximal area

25 × 227 at 0.155 C_L; 20 times during the impact, the atoms within 9 r0 of the axis point 0.1 L0 above
the anvil (≈ 280 atoms), their velocities minus the local mean over 3 r0 (correlative motion), tested
against the 2D Maxwell–Boltzmann (Rayleigh) law by md::maxwell_boltzmann_test (χ², 10 equal-probability
bins, 95 %).  Not rejected ("+") in {summary['taylor_maxwell_boltzmann'].get('consistent')} of {summary['taylor_maxwell_boltzmann'].get('tested')} tests, the first "+" at
t = {summary['taylor_maxwell_boltzmann'].get('first_consistent_time', -1):.0f} t0, while at the last test (t = {float(mbrows[-1]['time']):.0f} t0) the mean velocity has only come down to
{100*abs(float(mbrows[-1]['v_mean'])/MB['v_reduced']):.0f} % of v (the run ends there) — as the book finds, local
equilibrium is there "well before the impact ends" (at 95 % one false rejection in 20 is expected).
Rows: `md/taylor_maxwell_boltzmann.csv`.

![Fig. 3.5](md/fig_3_5.svg)

### Figs. 3.6–3.9 — temperature (tungsten preset, 25 × 227)

Kinetic temperature after removing the local mean velocity, k_B T = Σ m|v − v̄|²/(2(N − 1)) in a circle;
maps with R_av = 3 r0 on a 2 r0 grid; the probe of Fig. 3.9 sits at 0.2 L0 from the anvil on the axis.
Highest map value: {T700.get('max_field_temperature_K', 0):.0f} K at 700 m/s ({T700['v_over_CL']:.3f} C_L; book: "of the order of 4000 K", melting
3695 K), {T100.get('max_field_temperature_K', 0):.0f} K at 100 m/s.  Probe mean over the second half of the run:
R_av = 3, 6, 9 r0 → {Tlate['3']:.0f}, {Tlate['6']:.0f}, {Tlate['9']:.0f} K (Fig. 3.9: fast convergence with R_av).

![Fig. 3.6](md/fig_3_6.png) ![Fig. 3.7](md/fig_3_7.png) ![Fig. 3.9](md/fig_3_9.svg)

### Fig. 3.8 — dislocations from the nose corners (700 m/s, the first {t_last:.1f} ps)

The same projectile at {D.get('v_m_s', 0):.0f} m/s run for 0.25 L0/C_L, {len(dcount)} frames ({float(dcount[0]['time_ps']):.2f} … {t_last:.1f} ps).
Defect atoms (docs/equations/md_experiments.md M11: interior atoms whose coordination within {D['defects']['cutoff']} r0
is not 6): {", ".join(r['defects'] for r in dcount)} (rows: `md/taylor_D700_defect_counts.csv`).
Dislocations by Burgers circuits (M12: Delaunay triangulation of the current atoms, each bond mapped to the
nearest of the six lattice vectors after removing the local lattice rotation φ, defect regions = the triangles
whose bonds do not close; b = the closure failure of the circuit of bonds around a region, FS/RH, in the lattice
basis a1 = (1, 0), a2 = (1/2, √3/2) of the initial crystal; a region with b = 0 — a vacancy, a stretched bond —
is no dislocation): {", ".join(r['dislocations'] for r in dcount)} at the same frames
(rows: `md/taylor_D700_dislocations.csv`: core, b in the lattice and the lab frame, glide direction, φ, distance to the
nearer nose corner).  We trust a core when |φ| ≤ {ROT_OK:.0f}° around it (the mapping wraps at 30°; by {t_last:.1f} ps the
largest |φ| in the nose is {float(dcount[-1]['max_rotation_deg']):.0f}°).

**Where they are nucleated.** The first dislocations appear at {t_early:.2f} ps: {"; ".join(f"one {r['corner_distance']:.1f} r0 from the {side(r)} corner at ({r['x']:.1f}, {r['y']:.1f}) r0, b = {b_label(r['n1'], r['n2'])} (b at {b_angle(r)}°, glide along {r['glide_deg']:.0f}°)" for r in first) or "none"}
{"— one at each nose corner, mirror images of each other (reflecting x → −x reverses an FS/RH b, as here)." if mirror_ok else "."}
A core counts only once a circuit closes around it inside the crystal, i.e. once it has left the free surface, so
these are the first cores a few r0 off the corners (the frame before has {dcount[early_f - 1]['defects'] if early_f else '–'} defect atoms and {dcount[early_f - 1]['open_regions'] if early_f else '–'} regions still open to the surface;
these frames are {ps_per_t0 * (float(dcount[1]['time']) - float(dcount[0]['time'])):.2f} ps apart, the finer ones below see the first core from {tr_early[0]['born_ps'] if tr_early else float('nan'):.2f} ps).

{early_text}
{track_text}
**At {t_last:.1f} ps**{" the bands from the two corners have crossed in front of the nose (each half holds cores of the other corner's b)" if crossed else ""}: {len(lastf)} dislocations, {len(ok_last)}
trusted: {census_text(cen_last)}; {pairs_last} of the {len(ok_last)} have an opposite-b partner within {PAIR_R:.0f} r0,
net b left {b_label(*net['left'])}, right {b_label(*net['right'])}.
{book_text}
At 100 m/s nothing: {max_a100} defect atoms and {max_d100} dislocations at all {len(dc100)} frames (largest |φ| {max_rot100:.1f}°), and {max(full[100]['dislocations']) if full[100] else '–'} dislocations at most in the
whole 100 m/s run ({len(full[100]['dislocations']) if full[100] else 0} frames over 2 L0/C_L); the whole 700 m/s run holds {min(full[700]['dislocations']) if full[700] else 0}–{max(full[700]['dislocations']) if full[700] else 0} dislocations
at its {len(full[700]['dislocations']) if full[700] else 0} frames (from {full[700]['dislocations'][0] if full[700] else 0} at {full[700]['times'][0] * ps_per_t0:.1f} ps; in the hot, rotated nose the count is less sure).
(a) the deformed nose at {t_last:.1f} ps (grey), the defect atoms of that frame (red) and of {t_mid:.1f} ps (blue), and the
Burgers vectors of the trusted dislocations at {t_last:.1f} ps (black arrows); (b) the temperature map at {t_last:.1f} ps with those
cores (circles).  Fig. 3.8b's hot spots at the dislocations: the map points within 2 r0 of a defect atom of the last frame average {T_near:.0f} K
({len(near_T)} points), the other map points below y = 1.2 W0 {T_far:.0f} K ({len(far_T)} points): {100*(T_near/T_far-1):+.0f} %,
a weak concentration at this averaging radius (R_av = 3 r0 is wider than a band); the book's Fig. 3.8b is not in our text copy, so we cannot compare its magnitude.
The track picture shows every trusted core of the {len(dcount)} frames, coloured by time, with its b.

![Fig. 3.8](md/fig_3_8.png) ![Fig. 3.8, cores over time](md/fig_3_8_track.svg)

## §3.2 LJ planar impact (tungsten preset)

Flyer below the target, moving +y; the target's two outermost atoms at each far (top) corner are held in y
(supports).  σ_y: local virial stress (2.10) with the kinetic part about the local mean velocity, circle
of radius 2.5 r0 (3 r0 thin flyer) around P1–P5 on the axis; shock velocity from the times σ_y reaches
half of each gauge's own peak, P1 → P5; p_m = (1+ν)² σ_y/3 with ν = 1/3.  **Sizes**: the text prints
"21351×", "41351×", "7731×", "75731×"; its extraction writes "A × B" as "BA×" (checked on every other size
in the text, docs/scenes/md_experiments.md "Plate sizes as printed"), so (a) is 351 × 21 onto 351 × 41 and
(b) 731 × 7 onto 731 × 75 (59 942 atoms, target/flyer thickness 12.3, L0/w0 = 0.088: the three numbers the
book prints).  Earlier pages of ours read 51 × 21 onto 51 × 41 and 77 × 31 onto 77 × 757; the rows
plate_w51 and plate_thin_old rerun those readings.

{tbl(["run", "atoms", "v (m/s)", "peak σ_y P1…P5 (GPa)", "p_m at P1 (GPa)", "C_S (m/s)", "spall: depth from free surface / flyer thickness"],
     [[k, v['atoms'], v['v_m_s'], " / ".join(f"{s:.1f}" for s in v['peak_sigma_y_GPa']), f"{v['p_m_GPa']:.1f}", f"{v['shock_velocity_m_s']:.0f}" if v['shock_velocity_m_s'] > 0 else "– (no clean front)",
       (f"{v['spall_depth_from_free_surface']:.1f} / {v['flyer_thickness']:.1f} r0 (bond loss {100*v['spall_bond_loss']:.0f} %)" if v['spall_depth_from_free_surface'] > 0 else "no row lost ≥ 25 % of its bonds")]
      for k, v in pl.items()])}

Book: (a) σ_y = 27 GPa → p_m = 16 GPa, C_S ≈ 5500 m/s, a spall plane (Fig. 3.13); (b) 37 GPa, C_S ≈ 5550 m/s,
spall at the flyer thickness h_f from the free surface.  Here:

- **(a)** {pl['plate_700']['peak_sigma_y_GPa'][0]:.1f} GPa ({100*(pl['plate_700']['peak_sigma_y_GPa'][0]/27-1):+.0f} %) → p_m {pl['plate_700']['p_m_GPa']:.1f} GPa, C_S = {pl['plate_700']['shock_velocity_m_s']:.0f} m/s ({100*(pl['plate_700']['shock_velocity_m_s']/5500-1):+.0f} %), {spall(pl['plate_700'])}.
- **(b)** {pl['plate_thin']['peak_sigma_y_GPa'][0]:.1f} GPa at P1 ({100*(pl['plate_thin']['peak_sigma_y_GPa'][0]/37-1):+.0f} %), C_S = {pl['plate_thin']['shock_velocity_m_s']:.0f} m/s ({100*(pl['plate_thin']['shock_velocity_m_s']/5550-1):+.0f} %), {spall(pl['plate_thin'])}: the book's "as expected, at h_f".
  The peaks P1…P5 ({" / ".join(f"{s:.0f}" for s in pl['plate_thin']['peak_sigma_y_GPa'])} GPa) fall by {100*(1-pl['plate_thin']['peak_sigma_y_GPa'][4]/max(pl['plate_thin']['peak_sigma_y_GPa'])):.0f} % from the largest to P5 over the 64 r0 target; the book's
  Fig. 3.15 shows a clearer decay (its gauges' depths are not printed).  The pulse of a 5.2 r0 flyer is about 2 h_f ≈ 10 r0 long,
  not much longer than our 6 r0 gauge circle, so the gauge average blurs its peak.
- **1500 m/s** (twice the book's speed): {spall(pl['plate_1500'])}.
- **The stress level.** The peak is {100*(pl['plate_700']['peak_sigma_y_GPa'][0]/27-1):+.0f} % (a) and {100*(pl['plate_thin']['peak_sigma_y_GPa'][0]/37-1):+.0f} % (b) above the book.  Our numbers obey the jump condition
  σ_y = ρ C_S u_p with u_p = v/2 (equal plates) and the density of our 2D→3D conversion (one r0 of thickness: ρ = m/((√3/2) r0³) = {RHO_2D:.0f} kg/m³):
  ρ C_S u_p = {RHO_2D*pl['plate_700']['shock_velocity_m_s']*350/1e9:.1f} GPa against {pl['plate_700']['peak_sigma_y_GPa'][0]:.1f} measured in (a).  The book's own numbers imply
  ρ = σ_y/(C_S u_p) = {27e9/(5500*350):.0f} kg/m³ (a) and {37e9/(5550*450):.0f} kg/m³ (b), {100*(1-27e9/(5500*350)/RHO_2D):.0f} % and {100*(1-37e9/(5550*450)/RHO_2D):.0f} % below ours.  So in (a) about half of the
  difference is our faster shock ({100*(pl['plate_700']['shock_velocity_m_s']/5500-1):+.0f} %; the book calls its velocity measurement coarse) and half is how the 2D stress was turned
  into GPa, which the text does not give (our convention: per thickness r0, md/Units.hpp).  In (b) our shock is {100*(pl['plate_thin']['shock_velocity_m_s']/5550-1):+.0f} % faster
  over a 64 r0 target with gauges 13 r0 apart, where a time-of-arrival reading is coarse for us as for the book.
- **Width.** Width scan at 700 m/s, 41-row target (h_t = 34.6 r0): {", ".join(f"{w} wide {'spall' if pl[f'plate_w{w}']['spall_depth_from_free_surface'] > 0 else 'no spall'}" for w in [51, 101, 151, 201])}.
  Narrow plates are unloaded by the release waves from their lateral free edges (they reach the axis after
  25 r0/C_L ≈ 2.8 t0 at 51 wide) before the two reflected release waves meet (≈ (h_t + h_f)/C_L ≈ 5.8 t0 after impact);
  the book's 351 is wide enough.  The test `experiments: planar impact spalls only when the plates are wide enough`
  checks the same at half size (51 wide no spall, 101 wide spall within 1–1.5 h_f).  (b) at 77 wide: {spall(pl['plate_thin_w77'])} either.
  The earlier reading of (b), 77 × 31 onto 77 × 757, attenuates from {pl['plate_thin_old']['peak_sigma_y_GPa'][0]:.0f} to {pl['plate_thin_old']['peak_sigma_y_GPa'][4]:.0f} GPa over its 655 r0 target; {spall(pl['plate_thin_old'])}.
- **The spall plane and h_f.** (a) sits at {pl['plate_700']['spall_depth_from_free_surface']/pl['plate_700']['flyer_thickness']:.2f} h_f; with an 11-row flyer (plate_thinflyer, h_f = {pl['plate_thinflyer']['flyer_thickness']:.1f} r0) {spall(pl['plate_thinflyer'])};
  (b) at {pl['plate_thin']['spall_depth_from_free_surface']/pl['plate_thin']['flyer_thickness']:.2f} h_f.  The 2.5 r0 cutoff (plate_cut25; the crystal keeps the spacing r0, so it starts slightly out of
  equilibrium) raises the peak to {pl['plate_cut25']['peak_sigma_y_GPa'][0]:.1f} GPa; {spall(pl['plate_cut25'])}.
- At 100 m/s the attraction of the approaching faces gives the tensile precursor before the compression
  that the book describes for Fig. 3.11a; a 0.0 peak means the first pulse did not reach that gauge before
  its window closed.  Gauge depths (r0): (a) {", ".join(f"{d:.1f}" for d in pl['plate_700']['gauge_depth'])}; (b) {", ".join(f"{d:.1f}" for d in pl['plate_thin']['gauge_depth'])}.

![Fig. 3.11](md/fig_3_11.svg) ![Fig. 3.11, P1–P5](md/fig_3_11_all.svg) ![Fig. 3.15](md/fig_3_15.svg) ![Fig. 3.14: lost bonds](md/fig_3_14_profile.svg)

## Not done here

- LJ planar impact: the peak stress sits {100*(pl['plate_700']['peak_sigma_y_GPa'][0]/27-1):+.0f} % (a) and {100*(pl['plate_thin']['peak_sigma_y_GPa'][0]/37-1):+.0f} % (b) above the book's (half of it the 2D → GPa convention, which the text does not give); the spall plane of (a) sits at {pl['plate_700']['spall_depth_from_free_surface']/pl['plate_700']['flyer_thickness']:.2f} h_f, not at 1.
- Fig. 3.8: the Burgers circuits (M12) are trusted only where the local lattice rotation stays within ±{ROT_OK:.0f}° (by {t_last:.1f} ps {len(lastf) - len(ok_last)} of {len(lastf)} cores lie outside); cores closer than about two bonds merge (a close dipole reads b = 0, {sum(1 for r in ok_last if r['n1'] ** 2 + r['n1'] * r['n2'] + r['n2'] ** 2 > 1)} trusted core(s) at {t_last:.1f} ps carry |b| > r0); a core still joined to the free surface has no closed circuit and is not counted; the book's Fig. 3.8 picture is not in our text copy, so "two pairs" is our reading.
- Concrete plate impact (Fig. 3.17a), periodic laterally as the book: no spall crack at 0.04 C_L with the printed ε_cr = 0.1 % ({100*cs['concrete_low']['damage']:.0f} % of the links break; mirror planes: {100*cs['concrete_low_rollers']['damage']:.0f} %); at ε_cr ≥ 1 % the damage moves to the spall plane (damage at the spall plane, {cs['concrete_low_epscr0.03']['peak_damage_depth']/cs['concrete_low_epscr0.03']['flyer_thickness']:.2f} h_f, that cuts through the target only at 1 %, with damage spread over {100*cs['concrete_low_epscr1']['damaged_band_fraction']:.0f} % of h_t; crushing at 0.24 C_L); at 0.1 % no velocity puts the crack at h_f.
"""
    open(f"{root}/docs/results/md.md", "w").write(page)
    print(f"[results-md] wrote docs/results/md.md ({wall} s of runs)")


# Longitudinal wave speed of the 2D LJ crystal at the 1.5 r0 cutoff [r0/t0] ("exact C_L = 9", the
# Table 3.1 section of docs/results/md.md; taylor.v_over_CL in docs/scenes/md_experiments.md)
C_L_REDUCED = 9.0


def v_over_CL_of_ratio(argv):
    """Prints v / C_L for a velocity v in r0/t0 (Table 3.1's striking velocities). argv: [command, v]."""
    print(float(argv[1]) / C_L_REDUCED)


COMMANDS = {"write_page": write_page, "v_over_CL_of_ratio": v_over_CL_of_ratio}


def main(argv):
    """Runs COMMANDS[argv[1]] with argv[1:] (its argv[0] is the command name)."""
    if len(argv) < 2 or argv[1] not in COMMANDS:
        sys.exit(f"usage: python3 -m studies.md {{{'|'.join(COMMANDS)}}} ARGS...")
    return COMMANDS[argv[1]](argv[1:])


if __name__ == "__main__":
    main(sys.argv)
