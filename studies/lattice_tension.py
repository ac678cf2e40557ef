"""Lattice tension and biaxial study (scripts/results-lattice-tension): tables, fits, data/material_parameters.json and docs/results/lattice_tension.md.

Functions only; run as `python3 -m studies.lattice_tension FUNCTION ARGS...` (see main).
"""
import csv
import json
import math
import os
import sys

from studies.book import table_3_1
from studies.fits import bilinear_loglog, stats


def run_cost_row(argv):
    """Prints the cost.csv row of one run folder. argv: [prog, study, rate, dir, threads, wall_s]."""
    study, rate, d, threads, wall = argv[1:6]
    j = json.load(open(d + "/run.json"))
    runs = j["runs"]
    steps = sum(r["steps"] for r in runs) / len(runs)
    core = sum(r["wall_time_s"] for r in runs)
    print(f"{study},{rate},{runs[0]['method']},{len(runs)},{runs[0]['particles']},{steps:.0f},{runs[0]['dt']},{float(wall):.2f},{threads},{core:.1f},1")


def merge_cost(argv):
    """Puts the cached studies' cost rows before the other studies' rows. argv: [prog, cost_csv, cached_rows, header]."""
    path, cached, header = argv[1:4]
    ncol = len(header.split(","))
    new = [l for l in open(cached).read().splitlines() if l]
    studies = {l.split(",")[0] for l in new}
    old = open(path).read().splitlines()[1:] if os.path.exists(path) else []
    keep = []
    for l in old:
        f = l.split(",")
        if f[0] in studies or f[0] in ("table", "static"):
            continue
        keep.append(",".join(f + [""] * (ncol - 1 - len(f)) + (["1"] if len(f) < ncol else [])))
    open(path + ".tmp", "w").write("\n".join([header] + new + keep) + "\n")
    os.replace(path + ".tmp", path)


def write_page(argv):
    """Tables, fits, data/material_parameters.json, gnuplot scripts (in res) and docs/results/lattice_tension.md.
    argv: [command, root, N, NLOW, table_rates, curve_rates, obj_nx, obj_ny, res (the study's run folder),
    cavity_runs (the run folder of scripts/results-lattice-cavity: E_c from its region A at 0.135 C_L)]."""
    root, N, NLOW, TABLE_RATES, CURVE_RATES, OBJ_NX, OBJ_NY, res, cavity_runs = argv[1:10]
    docs = os.path.join(root, "docs/results/lattice_tension")
    out_md = os.path.join(root, "docs/results/lattice_tension.md")
    table_rates = TABLE_RATES.split()
    curve_rates = CURVE_RATES.split()

    def rows(path):
        with open(path) as f:
            return list(csv.DictReader(f))

    book = table_3_1()  # studies/book_values.json
    cost = rows(os.path.join(res, "cost.csv"))
    # ---- Table 3.1 -------------------------------------------------------------------
    table = []
    for r in table_rates:
        v = [float(x["sigma_m_over_E0"]) for x in rows(os.path.join(res, f"strength_{r}.csv"))]
        table.append((r, "dynamic") + stats(v))
    vs = [float(x["sigma_m_over_E0"]) for x in rows(os.path.join(res, "strength_static.csv"))]
    static = stats(vs)
    def strength_rows(name):  # {realization: row} of a results-folder strength file, {} when absent
        path = os.path.join(res, name)
        return {int(x["realization"]): x for x in rows(path)} if os.path.exists(path) else {}
    low41 = {r: strength_rows(f"strength_low41_{r}.csv") for r in ["1", "1e1"]}   # dynamic 41 x 121 (the 1 /s curve)
    qs41, qs85 = strength_rows("strength_qs41.csv"), strength_rows("strength_qs85.csv")  # quasi-static, same specimens
    dyn85_10 = strength_rows("strength_1e1.csv")                                   # dynamic 10 /s, 85 x 243
    SM = "sigma_m_over_E0"
    svr = os.path.join(root, "docs/results/strength_vs_rate.csv")
    with open(svr, "w") as f:
        f.write("strain_rate_per_s,realizations,mean,std,min,max,method,specimen\n")
        f.write(f"0,{static[0]},{static[1]:.6g},{static[2]:.6g},{static[3]:.6g},{static[4]:.6g},quasi_static,59x143\n")
        for r_ in ["1", "10"]:  # Table 3.1's 1 and 10 /s rows: the quasi-static (inertia-free) limit
            f.write(f"{r_},{static[0]},{static[1]:.6g},{static[2]:.6g},{static[3]:.6g},{static[4]:.6g},quasi_static_limit,59x143\n")
        for r_, d_ in low41.items():
            if d_:
                st_ = stats([float(x[SM]) for x in d_.values()])
                f.write(f"{float(r_):g},{st_[0]},{st_[1]:.6g},{st_[2]:.6g},{st_[3]:.6g},{st_[4]:.6g},dynamic,41x121\n")
        for r, meth, n, m, sd, lo, hi in table:
            f.write(f"{float(r):g},{n},{m:.6g},{sd:.6g},{lo:.6g},{hi:.6g},{meth},85x243\n")
    # ---- strength against rate (realization 0 of each curve rate) and its bilinear log-log fit
    pts = []
    for r in curve_rates:
        s = rows(os.path.join(res, f"curve_{r}.csv"))
        pts.append((float(r), max(float(x["sigma_y_over_E0"]) for x in s)))
    pts.sort()
    kbreak, za, zeta, zeta_se, pa, pb = bilinear_loglog(pts)
    with open(os.path.join(res, "strength_vs_rate_curves.csv"), "w") as f:
        f.write("strain_rate_per_s,sigma_m_over_E0\n")
        for a, b in pts:
            f.write(f"{a:g},{b:.6g}\n")
    # ---- objectivity and size --------------------------------------------------------
    obj = {}
    for dt in ["0.01", "0.001", "0.0001"]:
        s = rows(os.path.join(res, f"objectivity_dt{dt}.csv"))
        obj[dt] = max(float(x["sigma_y_over_E0"]) for x in s)
    size = {}
    for sz in ["21x61", "41x121", "61x183", "85x243"]:
        size[sz] = float(rows(os.path.join(res, f"size_{sz}.strength.csv"))[0]["sigma_m_over_E0"])
    # ---- lateral stress and gauges ---------------------------------------------------
    def lateral(rate):
        s = rows(os.path.join(res, f"curve_{rate}.csv"))
        pk = max(float(x["sigma_y_over_E0"]) for x in s)
        epk = [float(x["eps_y"]) for x in s if float(x["sigma_y_over_E0"]) == pk][0]
        return max(abs(float(x["sigma_x_over_E0"])) for x in s if float(x["eps_y"]) <= epk) / pk
    GAUGE_EPS = 3e-4  # compare at eps_y = 3e-4: t = 10, before the first transit (t ≈ 14) and the peak
    def gauge_dev(path, col):
        s = rows(path)
        last = min(s, key=lambda x: abs(float(x["eps_y"]) - GAUGE_EPS))
        return abs(float(last[col]) - float(last["eps_y"])) / float(last["eps_y"])
    gh = os.path.join(res, "homogeneous_3e3.csv")
    gn = os.path.join(res, "natural_3e3.csv")
    gdev = {c: (gauge_dev(gh, c), gauge_dev(gn, c) if os.path.exists(gn) else float("nan")) for c in ["eps_A1", "eps_A2", "eps_A3"]}
    nat_msg = open(os.path.join(res, "natural_1e7.stderr")).read().strip()
    # ---- biaxial ---------------------------------------------------------------------
    fits = {}
    for law in ["B5", "B8", "B10", "hooke", "B5_damaged"]:
        fits[law] = json.load(open(os.path.join(res, f"biaxial_{law}.fit.json")))
    # ---- material parameters (measured only) ------------------------------------------
    K0_over_E0 = 2.0 / 3.0  # K0 = E0/(3(1-2ν0)), ν0 = 1/4 (Constants.hpp)
    mp = {
        "sigma_m_over_K0": {"value": static[1] / K0_over_E0, "uncertainty": static[2] / K0_over_E0 / math.sqrt(static[0]),
                            "scene": "scenes/tension_book.toml --set tension.method=quasi_static --set lattice.nx=59 --set lattice.ny=143"},
        "tau0_over_K0": {"value": fits["B5"]["tau0_over_K0"], "uncertainty": fits["B5"]["tau0_over_K0_se"], "scene": "scenes/biaxial_book.toml"},
        "m0": {"value": fits["B5"]["m0"], "uncertainty": fits["B5"]["m0_se"], "scene": "scenes/biaxial_book.toml"},
        "tau0_damaged_over_K0": {"value": fits["B5_damaged"]["tau0_over_K0"], "uncertainty": fits["B5_damaged"]["tau0_over_K0_se"],
                                 "scene": "scenes/biaxial_book.toml --set biaxial.predamage=0.3"},
        "m0_damaged": {"value": fits["B5_damaged"]["m0"], "uncertainty": fits["B5_damaged"]["m0_se"],
                       "scene": "scenes/biaxial_book.toml --set biaxial.predamage=0.3"},
    }
    # ---- elastic moduli (T12): r_c = 0 first-rupture states, sigma_y = C11 eps_y, sigma_x = C12 eps_y
    def moduli(path):
        out = []
        for x in rows(path):
            ey = float(x["eps_y"])
            c11 = float(x["sigma_y_over_K0"]) * K0_over_E0 / ey
            c12 = float(x["sigma_x_over_K0"]) * K0_over_E0 / ey
            out.append(((c11 * c11 - c12 * c12) / c11, c12 / c11, float(x["damage_n_over_N"])))  # E^(eps)/E0, nu^(eps), n/N
        return out
    E_EPS0_OVER_E0 = 1.0 / (1.0 - 0.25 ** 2)  # (3.5): E^(eps) = E0/(1 - nu0^2) of the pristine ideal lattice
    mod = {pd: moduli(os.path.join(res, f"modulus_predamage_{pd}.csv")) for pd in ["0.0", "0.3"]}
    mod_stats = {pd: (stats([a / E_EPS0_OVER_E0 for a, _, _ in v]), stats([b for _, b, _ in v]), stats([c for _, _, c in v])) for pd, v in mod.items()}
    # E_c (comminuted modulus, Sec. 4.1.6: "estimated from the stagnation level achieved for n/N ~ 1 (Fig. 3.32b)"):
    # region A of the cavity at 0.135 C_L (mean over realizations, docs/results/lattice_cavity), effective stiffness (2.11),
    # averaged over the last 40 % of the output rows (the stagnation level); uncertainty: sd over that window.
    cav_file = os.path.join(cavity_runs, "rate_0.135", "regions.csv")
    mp_file = os.path.join(root, "data", "material_parameters.json")
    old_mp = json.load(open(mp_file)) if os.path.exists(mp_file) else {}
    ec = None
    if os.path.exists(cav_file):
        ra = [x for x in rows(cav_file) if x["region"] == "A"]
        win = ra[int(0.6 * len(ra)):]
        ec = (stats([float(x["E_over_E0"]) for x in win]), stats([float(x["broken_fraction"]) for x in win]),
              stats([float(x["nu"]) for x in win]), float(win[0]["time"]), float(win[-1]["time"]))
        mp["Ec_over_E0"] = {"value": ec[0][1], "uncertainty": ec[0][2],
                            "scene": "scenes/cavity_book.toml (region A at 0.135 C_L, stagnation level; rate_0.135/regions.csv of scripts/results-lattice-cavity)"}
    elif "Ec_over_E0" in old_mp:  # the cavity runs are not here: the value measured last time stays
        mp["Ec_over_E0"] = old_mp["Ec_over_E0"]
    s3 = mod_stats["0.3"][0]
    mp["E_tension_predamaged_over_E0"] = {"value": s3[1], "uncertainty": s3[2] / math.sqrt(s3[0]),
                                          "scene": "scenes/biaxial_book.toml --set biaxial.predamage=0.3 --set biaxial.ratios=[0.0] (plane-strain modulus over E0/(1-nu0^2), broken links open)"}
    mp_note = {"_comment": "Measured by scripts/results-lattice-tension (docs/results/lattice_tension.md). "
               "sigma_m_over_K0: quasi-static tension mean over the realizations (uncertainty: standard error); "
               "tau0/m0: straight-line fit tau_f = tau0 + m0 p_f of the first-rupture locus, p = -(1+nu0)(sx+sy)/3 "
               "(plane strain, as in (4.4c)); uncertainty: standard error of the fit. Ec_over_E0: comminuted modulus as the book defines it "
               "(Sec. 4.1.6, Fig. 3.32b): stagnation level of the effective stiffness (2.11) of cavity region A at 0.135 C_L "
               "(uncertainty: sd over the stagnation window); the continuum reads it as the comminuted-region modulus. "
               "E_tension_predamaged_over_E0: plane-strain tensile modulus of a specimen with 30 % of its links broken at random "
               "beforehand, over the pristine E0/(1-nu0^2) (uncertainty: standard error); the continuum does not read it."}
    origin = {"sigma_m_over_K0": ("lattice tension, quasi-static (Table 3.1 static row)", "scripts/results-lattice-tension", "docs/results/lattice_tension.md#table-31--dynamic-tensile-strength-σ_me0-1e-3"),
              "tau0_over_K0": ("lattice biaxial first-rupture locus, B = 5", "scripts/results-lattice-tension", "docs/results/lattice_tension.md#biaxial-test-τ0-and-m0-figs-328-329"),
              "m0": ("lattice biaxial first-rupture locus, B = 5", "scripts/results-lattice-tension", "docs/results/lattice_tension.md#biaxial-test-τ0-and-m0-figs-328-329"),
              "tau0_damaged_over_K0": ("lattice biaxial first-rupture locus, 30 % pre-damaged", "scripts/results-lattice-tension", "docs/results/lattice_tension.md#biaxial-test-τ0-and-m0-figs-328-329"),
              "m0_damaged": ("lattice biaxial first-rupture locus, 30 % pre-damaged", "scripts/results-lattice-tension", "docs/results/lattice_tension.md#biaxial-test-τ0-and-m0-figs-328-329"),
              "Ec_over_E0": ("lattice cavity expansion, region A stagnation at 0.135 C_L", "scripts/results-lattice-cavity (runs) and scripts/results-lattice-tension (value)", "docs/results/lattice_tension.md#elastic-moduli-pristine-30--pre-damaged-comminuted-t12"),
              "E_tension_predamaged_over_E0": ("lattice biaxial at r_c = 0, 30 % pre-damaged", "scripts/results-lattice-tension", "docs/results/lattice_tension.md#elastic-moduli-pristine-30--pre-damaged-comminuted-t12")}
    for k, v in mp.items():
        v["study"], v["script"], v["page"] = origin[k]
    os.makedirs(os.path.dirname(mp_file), exist_ok=True)
    with open(mp_file, "w") as f:
        json.dump({**mp_note, **mp}, f, indent=2)
        f.write("\n")
    # ---- plots -----------------------------------------------------------------------
    def gp(name, body):
        with open(os.path.join(res, name + ".gp"), "w") as f:
            f.write(f"set terminal svg size 800,560 dynamic noenhanced\nset output '{name}.svg'\nset datafile separator ','\nset key outside right\nset grid\n")
            f.write(body)
    plots = ", \\\n  ".join([f"'curve_low41_{r}.csv' using ($2*1e3):($4*1e3) with lines lw 2 title '{r} /s (41x121)'"
                             for r in ["1", "1e1"] if os.path.exists(os.path.join(res, f"curve_low41_{r}.csv"))] +
                            [f"'curve_{r}.csv' using ($2*1e3):($4*1e3) with lines title '{r} /s'" for r in curve_rates] +
                            [f"'curve_static_r0.csv' using ($2*1e3):($4*1e3) with lines dt 2 lw 2 title 'quasi-static (59x143)'"])
    gp("stress_strain", "set xlabel 'eps_y [1e-3]'\nset ylabel 'sigma_y/E0 [1e-3]'\nset title 'Fig. 3.23: stress-strain curves, realization 0, 85x243 unless labelled'\nplot " + plots + "\n")
    gp("lateral", "set xlabel 'eps_y [1e-3]'\nset ylabel 'stress/E0 [1e-3]'\nset title 'Fig. 3.19: sigma_y and sigma_x, homogeneous set-up'\n"
       "plot 'curve_1e3.csv' using ($2*1e3):($4*1e3) w l title 'sigma_y 1e3 /s', 'curve_1e3.csv' using ($2*1e3):($5*1e3) w l title 'sigma_x 1e3 /s', "
       "'curve_1e7.csv' using ($2*1e3):($4*1e3) w l title 'sigma_y 1e7 /s', 'curve_1e7.csv' using ($2*1e3):($5*1e3) w l title 'sigma_x 1e7 /s'\n")
    nat = ", 'homogeneous_3e3.csv' using 1:($2*1e3) w l lw 2 lc 'black' title 'global', 'natural_3e3.csv' using 1:($9*1e3) w l dt 2 title 'A1 natural', 'natural_3e3.csv' using 1:($11*1e3) w l dt 2 title 'A3 natural'" if os.path.exists(gn) else ""
    gp("gauges", "set xlabel 'time [reduced]'\nset ylabel 'strain [1e-3]'\nset title 'Figs. 3.20/3.21: local (A1 edge, A2, A3 centre) vs global strain, 41x121, 3e3 /s'\n"
       "plot 'homogeneous_3e3.csv' using 1:($9*1e3) w l title 'A1 homogeneous', 'homogeneous_3e3.csv' using 1:($10*1e3) w l title 'A2 homogeneous', 'homogeneous_3e3.csv' using 1:($11*1e3) w l title 'A3 homogeneous'" + nat + "\n")
    gp("strength_vs_rate", f"set logscale xy\nset format x '1e%T'\nset xlabel 'strain rate [1/s]'\nset ylabel 'sigma_m/E0'\nset title 'Fig. 3.26: dynamic strength vs rate (zeta = {zeta:.3f})'\n"
       f"f(x) = 10**({za}) * x**({zeta})\ng(x) = 10**({pa}) * x**({pb})\nset xrange [0.5:3e8]\n"
       "$book << EOD\n1,0.0649e-3\n10,0.0887e-3\n1e3,0.235e-3\n1e5,0.482e-3\n1e7,1.07e-3\nEOD\n"
       f"plot 'strength_vs_rate_curves.csv' using 1:2 w p pt 7 title 'realization 0', '{svr}' using (strcol(7) eq 'dynamic' && strcol(8) eq '85x243' ? $1 : 1/0):3:5:6 with yerrorbars title 'mean, min-max (85x243)', "
       f"'{svr}' using (strcol(7) eq 'dynamic' && strcol(8) eq '41x121' ? $1 : 1/0):3 w p pt 6 ps 1.5 title 'dynamic 41x121', "
       "$book using 1:2 w p pt 4 ps 1.5 title 'book Table 3.1', "
       f"'{svr}' using ($1==0?1:1/0):3 w p pt 9 ps 1.5 title 'quasi-static', (x<{pts[kbreak][0]}? f(x) : 1/0) title 'fit, rising branch', (x>={pts[kbreak-1][0]}? g(x):1/0) title 'fit, plateau'\n")
    gp("objectivity", "set xlabel 'eps_y [1e-3]'\nset ylabel 'sigma_y/E0 [1e-3]'\nset title 'Fig. 3.22a: time-step objectivity, 1e4 /s'\nplot " +
       ", ".join([f"'objectivity_dt{dt}.csv' using ($2*1e3):($4*1e3) w l title 'dt = {dt}'" for dt in ["0.01", "0.001", "0.0001"]]) + "\n")
    gp("size", "set xlabel 'eps_y [1e-3]'\nset ylabel 'sigma_y/E0 [1e-3]'\nset title 'Fig. 3.22b: size effect, 1e4 /s'\nplot " +
       ", ".join([f"'size_{sz}.csv' using ($2*1e3):($4*1e3) w l title '{sz}'" for sz in ["21x61", "41x121", "61x183", "85x243"]]) + "\n")
    for tag in ["1e8", "1e4", "1e2", "static"]:
        if not os.path.exists(os.path.join(res, f"damage_{tag}.dat")):
            continue
        with open(os.path.join(res, f"damage_{tag}.gp"), "w") as f:
            f.write(f"set terminal pngcairo size 420,1000 noenhanced\nset output 'damage_{tag}.png'\nset size ratio -1\nunset key\nunset xtics\nunset ytics\n"
                    f"set title 'Fig. 3.24: broken links, {tag}'\nplot 'damage_{tag}.dat' index 0 using 1:2:3:4 with vectors nohead lw 1 lc rgb '#d62728'\n")
    bx = ", ".join([f"'biaxial_{law}.csv' using ($8*1e3):($10*1e3) w lp title '{law}'" for law in ["B5", "B8", "B10", "hooke", "B5_damaged"]])
    f5, fd = fits["B5"], fits["B5_damaged"]
    gp("biaxial", "set xlabel 'p_f/K0 [1e-3] (plane strain, compressive +)'\nset ylabel 'tau_f/K0 [1e-3]'\nset title 'Fig. 3.29: first-rupture locus'\n"
       f"plot {bx}, {f5['tau0_over_K0']*1e3} + {f5['m0']}*x dt 2 title 'fit B5', {fd['tau0_over_K0']*1e3} + {fd['m0']}*x dt 3 title 'fit B5 damaged', 1.0 + 0.4*x lc 'black' dt 4 title 'book B5', 1000.0/1240 + 0.42*x lc 'grey' dt 4 title 'book damaged'\n")
    # ---- work-precision (error against cost) -----------------------------------------
    def wp(name, xcol, ycol):
        r = rows(os.path.join(res, name))
        ref = float(r[-1][ycol])
        out = []
        for x in r[:-1]:
            cost_ = float(x[xcol]) * float(x["particles"])
            out.append((x[list(x.keys())[0]], cost_, abs(float(x[ycol]) - ref) / abs(ref)))
        with open(os.path.join(res, name.replace(".csv", "_err.csv")), "w") as f:
            f.write("parameter,cost_particle_force_evaluations,relative_error\n")
            for a, b, c in out:
                f.write(f"{a},{b:.6g},{max(c, 1e-16):.6g}\n")
        return out
    wpd = wp("wp_dynamic.csv", "steps", "sigma_m_over_E0")
    wpq = wp("wp_quasi_static.csv", "fire_iterations", "sigma_m_over_E0")
    wpf = wp("wp_fire.csv", "fire_iterations", "tau_over_K0")
    gp("work_precision", "set logscale xy\nset xlabel 'cost [particle force evaluations]'\nset ylabel 'relative error'\n"
       "set title 'work-precision: sigma_m (dynamic dt; quasi-static increment), tau_f (FIRE tolerance)'\n"
       "plot 'wp_dynamic_err.csv' using 2:3 w lp title 'dynamic: dt 0.01..0.0003 vs 1e-4, 1e4 /s', "
       "'wp_quasi_static_err.csv' using 2:3 w lp title 'quasi-static: increment 4e-5..5e-6 vs 2.5e-6', "
       "'wp_fire_err.csv' using 2:3 w lp title 'biaxial: FIRE force_tol 1e-4..1e-8 vs 1e-10'\n")
    # ---- markdown --------------------------------------------------------------------
    def e3(v):
        return f"{v*1e3:.4g}"
    L = []
    A = L.append
    A("# Lattice tension and biaxial virtual tests (§3.3)\n")
    A("Regenerated by `scripts/results-lattice-tension` (sizes in its header; this page: "
      f"Table 3.1 dynamic realizations {', '.join(f'{n_} at {r_} /s' for r_, _, n_, *_ in table)}; {NLOW} quasi-static specimens). Build: `$BRITTLE_BUILD/bin/brittle-lattice`. "
      "Book set-up: k̄ = 50, α_l = 0.01, β_l = 0.6, B = 5, ε_cr = 0.1 %, alumina mapping 1 reduced time = 1e-8 s (preset `alumina_book`). "
      "Stresses are the specimen-average virial stress (T1), tension positive. Equations: docs/equations/lattice_tension.md.\n")
    A("## Table 3.1 — dynamic tensile strength σ_m/E0 [×1e-3]\n")
    A("| ε̇ [1/s] | method | n | mean | std | max | min | max/min | book mean | book std | mean/book |")
    A("|---|---|---|---|---|---|---|---|---|---|---|")
    for tag, lab in [("1", "1"), ("10", "10")]:
        b = book[tag]
        A(f"| {lab} | quasi-static limit (59×143) | {static[0]} | {e3(static[1])} | {e3(static[2])} | {e3(static[4])} | {e3(static[3])} | {static[4]/static[3]:.3g} | {b[0]} | {b[1]} | {static[1]*1e3/b[0]:.2f} |")
    for r_, lab in [("1", "1"), ("1e1", "10")]:
        if low41[r_]:
            b = book[lab]
            st_ = stats([float(x[SM]) for x in low41[r_].values()])
            A(f"| {lab} | dynamic (41×121) | {st_[0]} | {e3(st_[1])} | {e3(st_[2])} | {e3(st_[4])} | {e3(st_[3])} | {st_[4]/st_[3]:.3g} | {b[0]} | {b[1]} | {st_[1]*1e3/b[0]:.2f} |")
    for r, meth, n, m, sd, lo, hi in table:
        b = next((v for k, v in book.items() if float(k) == float(r)), None)  # "1e1" is the book's "10"
        A(f"| {r} | dynamic (85×243) | {n} | {e3(m)} | {e3(sd)} | {e3(hi)} | {e3(lo)} | {hi/lo:.3g} | {b[0] if b else ''} | {b[1] if b else ''} | {m*1e3/b[0]:.2f} |" if b else "")
    A("")
    A("Machine-readable: `docs/results/strength_vs_rate.csv` (the quasi-static row has strain_rate_per_s = 0; the 1 and 10 /s "
      "rows of the quasi-static limit repeat it with method `quasi_static_limit`; column `specimen`).\n")
    # ---- the same specimens under both methods (paired: method against size and rate)
    pair = []  # (specimen, realization, quasi-static, dynamic 10 /s, dynamic 1 /s)
    for k in sorted(qs41):
        if k in low41["1e1"] or k in low41["1"]:
            pair.append(("41×121", k, float(qs41[k][SM]), float(low41["1e1"][k][SM]) if k in low41["1e1"] else None,
                         float(low41["1"][k][SM]) if k in low41["1"] else None))
    for k in sorted(qs85):
        if k in dyn85_10:
            pair.append(("85×243", k, float(qs85[k][SM]), float(dyn85_10[k][SM]), None))
    if pair:
        A("### The same specimens quasi-statically and dynamically (method against size and rate)\n")
        A("σ_m/E0 [×1e-3], realization k of each specimen size (the same disorder under both methods):\n")
        A("| specimen | realization | quasi-static | dynamic 10 /s | dynamic 1 /s | 10 /s / quasi-static | 1 /s / 10 /s |\n|---|---|---|---|---|---|---|")
        for sp, k, q_, d10, d1 in pair:
            A(f"| {sp} | {k} | {e3(q_)} | {e3(d10) if d10 else '—'} | {e3(d1) if d1 else '—'} | {d10/q_:.3f} | " + (f"{d1/d10:.3f}" if d1 and d10 else "—") + " |")
        st59 = stats(vs[:3])
        A(f"| 59×143 (Table 3.1's quasi-static specimen) | 0–2 | {e3(st59[1])} (mean) | | | | |")
        A("")
        # energies of the slow dynamic runs at the peak: the kinetic background the broken links leave behind
        ke = []
        for r_, lab in [("1", "1"), ("1e1", "10")]:
            path = os.path.join(res, f"curve_low41_{r_}.csv")
            crow = [c for c in cost if c["study"] == f"low41_{r_}"]
            if os.path.exists(path) and crow:
                c_ = rows(path)
                pk_ = max(c_, key=lambda x: float(x["sigma_y_over_E0"]))
                npart = float(crow[0]["particles"])
                ke.append((lab, float(pk_["eps_y"]), float(pk_["kinetic"]), float(pk_["potential"]), float(pk_["rupture"]),
                           float(pk_["damage_n_over_N"]), float(pk_["kinetic"]) / npart))
        if ke:
            A("Energies at the peak of the 41×121 dynamic runs (realization 0; reduced units, whole specimen; no damping, so what the "
              "broken links release stays as waves): "
              + "; ".join(f"{lab} /s: ε_y = {e3(e_)}e-3, n/N = {d_:.2g}, kinetic {k_:.3g} (**{kpp:.2g} per particle**), "
                          f"potential {p_:.3g}, released by broken links {ru_:.3g}" for lab, e_, k_, p_, ru_, d_, kpp in ke) + ".\n")
    # ---- thermal background (T13)
    thp = os.path.join(res, "thermal.csv")
    if os.path.exists(thp):
        import tomllib
        with open(os.path.join(root, "scenes/tension_book.toml"), "rb") as f_:
            lat = tomllib.load(f_)["lattice"]
        th = rows(thp)
        levels = []
        for x in th:
            if x["thermal_kinetic"] not in levels:
                levels.append(x["thermal_kinetic"])
        base = stats([float(x["sigma_m_over_E0"]) for x in th if float(x["thermal_kinetic"]) == 0.0])
        A("### A thermal background (T13): does the kinetic energy of the slow runs lower the strength?\n")
        A("Dynamic 1e2 /s on 41×121 (the same specimens, realizations 0 … n−1) with kT per free particle added to the "
          "initial field (Maxwell–Boltzmann).  Predicted link-strain sd √(kT/(3k̄))/ε_cr (T13; k̄ = "
          f"{lat['k_mean']:g}, ε_cr = {lat['eps_cr']:g}); kinetic energy per particle at the first broken link and at the peak (realizations kept):\n")
        A("| kT [reduced] | n | σ_m/E0 [×1e-3] | sd | / (kT = 0) | strain sd / ε_cr (T13) | kinetic per particle at first break | at peak |\n|---|---|---|---|---|---|---|---|")
        for lv in levels:
            xs = [x for x in th if x["thermal_kinetic"] == lv]
            if xs[0]["realization"] == "refused":
                A(f"| {lv} | — | refused: {xs[0]['sigma_m_over_E0']} | | | {math.sqrt(float(lv) / (3.0 * lat['k_mean'])) / lat['eps_cr']:.3g} | | |")
                continue
            st_ = stats([float(x["sigma_m_over_E0"]) for x in xs])
            kb_ = [float(x["kinetic_per_particle_first_break"]) for x in xs if x["kinetic_per_particle_first_break"] != "nan"]
            kp_ = [float(x["kinetic_per_particle_at_peak"]) for x in xs if x["kinetic_per_particle_at_peak"] != "nan"]
            sd_strain = math.sqrt(float(lv) / (3.0 * lat["k_mean"])) / lat["eps_cr"]
            A(f"| {lv} | {st_[0]} | {e3(st_[1])} | {e3(st_[2])} | {st_[1]/base[1]:.3f} | {sd_strain:.3g} | "
              f"{(sum(kb_)/len(kb_)) if kb_ else float('nan'):.2g} | {(sum(kp_)/len(kp_)) if kp_ else float('nan'):.2g} |")
        A("")

    A("@@DISCUSSION_TABLE@@\n")
    A("## Stress–strain curves (Fig. 3.23), lateral stress (Fig. 3.19), damage (Fig. 3.24)\n")
    A("![stress-strain](lattice_tension/stress_strain.svg)\n")
    A("![lateral](lattice_tension/lateral.svg)\n")
    A(f"Largest |σ_x|/σ_m before the peak: " + ", ".join(f"{r} /s: {lateral(r):.3f}" for r in curve_rates) + ".\n")
    A("Damage patterns (broken links, realization 0): " + " ".join(f"![damage {t}](lattice_tension/damage_{t}.png)" for t in ["1e8", "1e4", "1e2", "static"]) + "\n")
    A("## Local and global strain (Figs. 3.20, 3.21)\n")
    A("![gauges](lattice_tension/gauges.svg)\n")
    A("| gauge | |ε_local − ε_y|/ε_y, homogeneous | natural set-up |\n|---|---|---|")
    for c, (h, n_) in gdev.items():
        A(f"| {c[4:]} | {h:.3f} | {n_:.3f} |")
    A("\n(41×121, 3e3 /s, at ε_y = 3e-4, t = 10, i.e. 0.7 of one wave transit L/C_L ≈ 14.)\n")
    A("The natural set-up at 1e7 /s is refused:\n\n```\n" + nat_msg + "\n```\n")
    A("## Strength against rate (Fig. 3.26)\n")
    A("![strength vs rate](lattice_tension/strength_vs_rate.svg)\n")
    A(f"Bilinear log–log fit over the realization-0 strengths at {', '.join(curve_rates)} /s: the break is between {pts[kbreak-1][0]:g} and {pts[kbreak][0]:g} /s; "
      f"rising branch σ_m ∝ ε̇^ζ with **ζ = {zeta:.3f} ± {zeta_se:.3f}**, plateau slope {pb:.3f}.\n")
    A("## Time-step objectivity and size effect (Fig. 3.22)\n")
    A("![objectivity](lattice_tension/objectivity.svg) ![size](lattice_tension/size.svg)\n")
    A(f"Peak σ_m/E0 [×1e-3] at 1e4 /s ({OBJ_NX}×{OBJ_NY}): " + ", ".join(f"δt = {k}: {e3(v)}" for k, v in obj.items()) +
      f"; largest relative difference {max(obj.values())/min(obj.values())-1:.2%}.\n")
    A("Size effect at 1e4 /s (realization 0, δt automatic): " + ", ".join(f"{k}: {e3(v)}" for k, v in size.items()) + ".\n")
    A("## Disorder sensitivity (book footnotes 15, 16)\n")
    A("σ_m/E0 [×1e-3] on 21×61, 3 realizations each; quasi-static (static limit) and dynamic at 1e7 /s (plateau):\n")
    A("| β_l | quasi-static mean | std | 1e7 /s mean | std | plateau / static |\n|---|---|---|---|---|---|")
    dis = rows(os.path.join(res, "disorder.csv"))
    for b in ["0.6", "0.3", "0.0"]:
        qs_ = [x for x in dis if x["beta_l"] == b and x["method"] == "quasi_static"][0]
        dy_ = [x for x in dis if x["beta_l"] == b and x["method"] == "dynamic"][0]
        A(f"| {b} | {e3(float(qs_['mean']))} | {e3(float(qs_['std']))} | {e3(float(dy_['mean']))} | {e3(float(dy_['std']))} | {float(dy_['mean'])/float(qs_['mean']):.2f} |")
    A("")
    A("@@DISCUSSION_DISORDER@@\n")
    A("## Work-precision\n")
    A("![work-precision](lattice_tension/work_precision.svg)\n")
    A("| solver | parameter | cost [particle force evaluations] | relative error |\n|---|---|---|---|")
    for lab, data in [("dynamic (Verlet), σ_m at 1e4 /s, vs δt = 1e-4", wpd), ("quasi-static tension, σ_m, vs Δε = 2.5e-6", wpq), ("biaxial FIRE, τ_f at r_c = 1, vs tol 1e-10", wpf)]:
        for a, b, c in data:
            A(f"| {lab} | {a} | {b:.3g} | {c:.2e} |")
    A("")
    A("## Biaxial test: τ0 and m0 (Figs. 3.28, 3.29)\n")
    A("![biaxial](lattice_tension/biaxial.svg)\n")
    A("| law | specimen | τ0/K0 | ± | m0 | ± | R² | book τ0/K0 | book m0 |\n|---|---|---|---|---|---|---|---|---|")
    for law, lab in [("B5", "pristine"), ("B8", "pristine"), ("B10", "pristine"), ("hooke", "pristine"), ("B5_damaged", "n/N = 0.3 (random)")]:
        f_ = fits[law]
        bk = ("1/1000 = 1.0e-3", "0.4") if law == "B5" else (("1/1240 = 8.06e-4", "0.42") if law == "B5_damaged" else ("", ""))
        A(f"| {law.replace('_damaged','')} | {lab} | {f_['tau0_over_K0']:.4g} | {f_['tau0_over_K0_se']:.2g} | {f_['m0']:.4g} | {f_['m0_se']:.2g} | {f_['r2']:.4f} | {bk[0]} | {bk[1]} |")
    A(f"\nWith the 2D pressure p′ = −(σx+σy)/2 instead: B5 τ0/K0 = {f5['two_d']['tau0_over_K0']:.4g}, m0 = {f5['two_d']['m0']:.4g}.\n")
    A("Material parameters for the continuum model: `data/material_parameters.json` (measured values only, each with the study, script and page that produced it; data/README.md).\n")
    A("### Elastic moduli: pristine, 30 % pre-damaged, comminuted (T12)\n")
    A("| specimen | n | n/N | E^(ε)/E^(ε)_0 | ± sd | ν^(ε) | book |\n|---|---|---|---|---|---|---|")
    for pd, lab, bk in [("0.0", "pristine, 101×117, α_l = 0.01, β_l = 0.6", "≈ 1 (E^(ε)_0 = E0/(1 − ν0²), ν^(ε) = 1/3 ideal)"),
                        ("0.3", "30 % of links broken at random beforehand (tension: broken links open)", "—")]:
        e_, nu_, d_ = mod_stats[pd]
        A(f"| {lab} | {e_[0]} | {d_[1]:.3f} | {e_[1]:.4f} | {e_[2]:.4f} | {nu_[1]:.4f} | {bk} |")
    if ec:
        A(f"| cavity region A at 0.135 C_L, stagnation (t = {ec[3]:.2f}–{ec[4]:.2f}), (2.11), mean over realizations | {ec[0][0]} rows | {ec[1][1]:.3f} | {ec[0][1]:.4f} (E/E0) | {ec[0][2]:.4f} | {ec[2][1]:.3f} (ν) | E_c = 0.45 E0 at n/N ≈ 1 (§4.1.6) |")
    A("")
    A("@@DISCUSSION_MODULI@@\n")
    A("@@DISCUSSION_BIAXIAL@@\n")
    A("## Cost\n")
    A("Rows `table`, `static`, `low41_*`, `qs41`, `qs85`, `thermal_*` come from the run cache (`out/studies/lattice_tension/cache/`, not committed, one folder "
      "per run's parameters; wall: sum over the invocations that made it, `pieces`, which ran at different times and loads; rows "
      "imported from the earlier page keep that run's wall; core-s: sum of the realizations' own wall times).\n")
    A("| study | ε̇ [1/s] | method | realizations | particles | steps (or FIRE iterations) per realization | δt | wall [s] | threads | core-s | pieces |\n|---|---|---|---|---|---|---|---|---|---|---|")
    for c in cost:
        A(f"| {c['study']} | {c['strain_rate_per_s']} | {c['method']} | {c['realizations']} | {c['particles']} | {c['steps_per_realization']} | {c['dt']} | {c['wall_s_total']} | {c['threads']} | {c['core_s']} | {c['pieces']} |")
    A("")
    tab = [c for c in cost if c["study"] in ("table", "static")]
    tab_wall = sum(float(c["wall_s_total"]) for c in tab)
    tab_core = sum(float(c["core_s"]) for c in tab if c["core_s"])
    tab_spec = " + ".join(f"{c['realizations']} × {c['strain_rate_per_s'] if c['study'] == 'table' else 'static'}" for c in tab)
    A(f"**Table 3.1 study as run ({tab_spec}): {tab_wall:.0f} s = {tab_wall/60:.1f} min wall on 2 threads, {tab_core/60:.0f} core-min** "
      "(one realization per thread; a shared 2-core machine, so the timings carry the load of other jobs).\n")
    A("@@DISCUSSION_COST@@\n")
    txt = "\n".join(L)
    disc = os.path.join(docs, "discussion.md")
    if os.path.exists(disc):
        parts = open(disc).read().split("<!-- ")
        for p_ in parts[1:]:
            key, body = p_.split(" -->", 1)
            txt = txt.replace("@@" + key.strip() + "@@", body.strip())
    for key in ["DISCUSSION_TABLE", "DISCUSSION_BIAXIAL", "DISCUSSION_COST", "DISCUSSION_DISORDER", "DISCUSSION_MODULI"]:
        txt = txt.replace("@@" + key + "@@", "")
    open(out_md, "w").write(txt)


def run_row(argv):
    """Prints "PARAMETER,steps,particles,sigma_m_over_E0" of the first run of a run.json. argv: [command, run_json, parameter]."""
    r = json.load(open(argv[1]))["runs"][0]
    print(f"{argv[2]},{r['steps']},{r['particles']},{r['sigma_m_over_E0']}")


# particles of the biaxial work-precision specimen (21 x 25, scripts/results-lattice-tension)
FIRE_SPECIMEN_PARTICLES = 525


def locus_row(argv):
    """Prints "PARAMETER,fire_iterations,particles,tau_over_K0" of the first point of a locus.csv. argv: [command, locus_csv, parameter]."""
    r = list(csv.DictReader(open(argv[1])))[0]
    print(f"{argv[2]},{r['fire_iterations']},{FIRE_SPECIMEN_PARTICLES},{r['tau_over_K0']}")


def strength_row(argv):
    """Prints "PREFIX,n,mean,std" of the strength summary of a run.json. argv: [command, run_json, prefix]."""
    j = json.load(open(argv[1]))["strength"]
    print(f"{argv[2]},{j['n']},{j['mean']},{j['std']}")


COMMANDS = {"run_cost_row": run_cost_row, "merge_cost": merge_cost, "write_page": write_page, "run_row": run_row,
            "locus_row": locus_row, "strength_row": strength_row}


def main(argv):
    """Runs COMMANDS[argv[1]] with argv[1:] (its argv[0] is the command name)."""
    if len(argv) < 2 or argv[1] not in COMMANDS:
        sys.exit(f"usage: python3 -m studies.lattice_tension {{{'|'.join(COMMANDS)}}} ARGS...")
    return COMMANDS[argv[1]](argv[1:])


if __name__ == "__main__":
    main(sys.argv)
