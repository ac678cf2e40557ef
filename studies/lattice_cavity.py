"""Lattice cavity-expansion study (scripts/results-lattice-cavity): ensemble analysis, plot data and docs/results/lattice_cavity.md.

Functions only; run as `python3 -m studies.lattice_cavity FUNCTION ARGS...` (see main).
"""
import csv
import glob
import json
import math
import os
import sys

from studies.fits import fit_slope, mean_std


def write_page(argv):
    """Analyses the ensembles in runs_dir, writes the plot data and plots.gp there, summary.json into
    docs_dir and the page beside docs_dir.  argv: [command, runs_dir, study (0|1), docs_dir]."""
    out, study, docs = argv[1], argv[2] == "1", argv[3]
    rates = ["0.135", "0.08", "0.04", "0.022", "0.0135", "0.007", "0.00135"]
    hi = ["0.135", "0.08", "0.04"]; lo = ["0.022", "0.0135", "0.007", "0.00135"]
    CL = 7.5
    STATIC = 0.0086  # (3.8): the static (quasi-static expansion) cavity traction of the book's lattice [K0]
    R_FRONT = 38.0   # [l_c]: inner edge of the 10 l_c absorbing layer of the 101 x 117 lattice, less 2 l_c
    FRONT_GAP = 3.0  # [l_c]: a front is fitted once it is this far beyond the rim (clear of the start-up)
    LATE_PEAK_DA = 0.1  # [l_c]: the wall rim's first contact with the perimeter (an impact) is over by then
    def rows(path): return list(csv.DictReader(open(path)))
    def front_velocities(path):
        fr = rows(path)
        t = [float(x["time"]) for x in fr]; rim = [float(x["rim_radius_over_lc"]) for x in fr]
        def vel(key):
            f = [float(x[key]) for x in fr]
            k = [i for i in range(len(t)) if f[i] > rim[i] + FRONT_GAP and f[i] < R_FRONT]
            return fit_slope([t[i] for i in k], [f[i] for i in k]) / CL if len(k) >= 3 else float("nan")
        return vel("comminuted_front_over_lc"), vel("damage_front_over_lc")
    def analyse(name, rate):
        d = os.path.join(out, name)
        tr = rows(os.path.join(d, "traction_mean.csv"))
        da = [float(x["delta_a_over_lc"]) for x in tr]; m = [float(x["sigma_r_over_K0_mean"]) for x in tr]
        sd = [float(x["sigma_r_over_K0_std"]) for x in tr]
        peak = max(m); ipk = m.index(peak)
        peak_late = max(v for a, v in zip(da, m) if a >= LATE_PEAK_DA)
        tail = [v for a, v in zip(da, m) if a >= 0.6*da[-1]]
        sat = sum(tail)/len(tail)
        files = sorted(glob.glob(os.path.join(d, "fronts", "*.csv"))) or [os.path.join(d, "fronts.csv")]
        vs = [front_velocities(f) for f in files]
        vc = mean_std([v[0] for v in vs]); vd = mean_std([v[1] for v in vs])
        info = json.load(open(os.path.join(d, "run.json")))
        # traction in windows of Δa (the low-rate curves: rising, falling or level)
        win = {}
        for lo_, hi_ in [(0.5, 1.0), (1.0, 2.0), (2.0, 3.0), (3.0, 4.0), (4.0, 5.0)]:
            v = [x for a, x in zip(da, m) if lo_ <= a < hi_]
            win[f"{lo_:g}-{hi_:g}"] = sum(v)/len(v) if len(v) >= 2 and da[-1] >= hi_ - 0.05 else float("nan")
        return dict(peak=peak, peak_da=da[ipk], peak_late=peak_late, wall=info["wall_time_s"], threads=info["threads"], sat=sat, ratio=sat/peak, v_comm=vc, v_dam=vd, windows=win,
                    da_end=da[-1], n=info["realizations"], front=1.8*float(rate), nx=info["lattice_nx"], ny=info["lattice_ny"],
                    std_end=sum(sd[-5:])/max(1, len(sd[-5:])), fronts_from=len(files) if len(files) > 1 else "realization 0")
    S = {r: analyse("rate_"+r, r) for r in rates}
    W, T = {}, {}
    if study:
        W = {r: analyse("wall_"+r, r) for r in hi}
        for c in ["0.75", "0.9"]:
            T[("kinematic", c)] = analyse("kinematic_0.135_c"+c, "0.135")
            T[("wall", c)] = analyse("wall_0.135_c"+c, "0.135")
        T[("kinematic", "0.5")] = S["0.135"]; T[("wall", "0.5")] = W["0.135"]
    def jsonable(x):
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in x.items()}
    json.dump({"rates": {r: jsonable(S[r]) for r in S}, "wall": {r: jsonable(W[r]) for r in W},
               "thresholds": {f"{k[0]}_{k[1]}": jsonable(v) for k, v in T.items()}},
              open(os.path.join(docs, "summary.json"), "w"), indent=1)

    # energies (sum over regions) at 0.135 and 0.00135 for Fig. 3.33; damage per region at 0.135 (Fig. 3.36)
    for r in ["0.135", "0.00135"]:
        reg = rows(os.path.join(out, "rate_"+r, "regions.csv"))
        by_t = {}
        for x in reg:
            e = by_t.setdefault(float(x["time"]), [float(x["delta_a_over_lc"]), 0.0, 0.0, 0.0])
            e[1] += float(x["kinetic_energy"]); e[2] += float(x["potential_energy"]); e[3] += float(x["rupture_energy"])
        with open(os.path.join(out, "energies_"+r+".dat"), "w") as f:
            f.write("# time delta_a K P D total\n")
            for t in sorted(by_t):
                a, K, P, D = by_t[t]; f.write(f"{t} {a} {K} {P} {D} {K+P+D}\n")
    reg = rows(os.path.join(out, "rate_0.135", "regions.csv"))
    with open(os.path.join(out, "damage_regions_0.135.dat"), "w") as f:
        for g in "ABCDE":
            f.write(f"# region {g}\n")
            for x in reg:
                if x["region"] == g: f.write(f'{x["delta_a_over_lc"]} {x["broken_fraction"]}\n')
            f.write("\n\n")

    # gnuplot scripts
    gp = []
    gp.append("set terminal pngcairo size 1000,700 noenhanced\nset datafile separator ','\nset key top right\n"
              "set xlabel 'delta a / l_c'\nset ylabel 'sigma_r^c / K0'\nset grid\n")
    COLOURS = {"0.135": "#1f77b4", "0.08": "#d62728", "0.04": "#2ca02c", "0.022": "#9467bd", "0.0135": "#ff7f0e", "0.007": "#17becf", "0.00135": "#000000"}
    def rate_of(d): return d.split("_")[1]
    def trace(d, title, lw=2, dt=1): return f"'{d}/traction_mean.csv' every ::1 using 2:3 with lines lw {lw} dt {dt} lc rgb '{COLOURS[rate_of(d)]}' title '{title}'"
    def band(d): return f"'{d}/traction_mean.csv' every ::1 using 2:($3-$4):($3+$4) with filledcurves fs transparent solid 0.2 noborder lc rgb '{COLOURS[rate_of(d)]}' notitle"
    gp.append("set output 'traction_high.png'\nset title 'Fig. 3.37a: radial traction at the rim, mean +- std'\n"
              "plot " + ", ".join([band("rate_"+r) for r in hi] + [trace("rate_"+r, f"adot = {r} C_L") for r in hi] +
                                 [f"{1.8*float(r)} with lines dt 2 lc 'gray' title '(3.6) rho C_L adot at {r}'" for r in hi]) + "\n")
    gp.append("set output 'traction_low.png'\nset title 'Fig. 3.37b: radial traction at the rim (absorbing boundary), mean +- std'\n"
              "plot " + ", ".join([band("rate_"+r) for r in lo] + [trace("rate_"+r, f"adot = {r} C_L") for r in lo] +
                                 [f"{STATIC} with lines dt 2 lw 2 lc 'black' title '(3.8) static value 0.0086 K0'"]) + "\n")
    if study:
        gp.append("set output 'traction_rim_laws.png'\nset title 'rim laws: kinematic (solid) and wall (dashed), mean of 10 realizations'\n"
                  "plot " + ", ".join([trace("rate_"+r, f"kinematic {r} C_L") for r in hi] + [trace("wall_"+r, f"wall {r} C_L", 2, 2) for r in hi]) + "\n")
    gp.append("set datafile separator whitespace\nset output 'damage_regions.png'\nset title 'Fig. 3.36: broken-link fraction n/N per region, adot = 0.135 C_L'\n"
              "set ylabel 'n/N'\nplot " + ", ".join(f"'damage_regions_0.135.dat' index {k} using 1:2 with lines lw 2 title 'region {g}'" for k, g in enumerate("ABCDE")) + "\n")
    for r in ["0.135", "0.00135"]:
        gp.append(f"set output 'energies_{r}.png'\nset title 'Fig. 3.33: energies in the regions, adot = {r} C_L'\nset xlabel 'time (reduced)'\nset ylabel 'energy (reduced)'\n"
                  f"plot 'energies_{r}.dat' using 1:6 with lines lw 2 title 'total K+P+D', '' using 1:3 with lines lw 2 title 'kinetic K', "
                  f"'' using 1:4 with lines lw 2 title 'potential P', '' using 1:5 with lines lw 2 title 'rupture D'\n")
    pats = ["0.135", "0.04", "0.0135", "0.00135"]
    gp.append("set terminal pngcairo size 1600,450 noenhanced\nset output 'damage_patterns.png'\nunset grid\nset multiplot layout 1,4 title 'Fig. 3.31: broken links at the end of the run (realization 0)'\n"
              "set size ratio -1\nunset key\nunset xlabel\nunset ylabel\n")
    for r in pats:
        gp.append(f"set title 'adot = {r} C_L'\nplot 'rate_{r}/damage.dat' index 0 using 1:2:3:4 with vectors nohead lw 1 lc rgb '#d62728'\n")
    gp.append("unset multiplot\n")
    open(os.path.join(out, "plots.gp"), "w").write("".join(gp).replace("set output '", f"set output '{docs}/"))

    def f(x, p=3): return "nan" if isinstance(x, float) and math.isnan(x) else f"{x:.{p}f}"
    def ms(v, p=3): return "nan" if math.isnan(v[0]) else (f"{v[0]:.{p}f} ± {v[1]:.{p}f}" + ("" if v[2] >= 10 else f" ({v[2]})"))
    md = []
    md.append("# Lattice cavity expansion (§3.4, Figs. 3.31–3.37)\n\n")
    md.append("Regenerated by `scripts/results-lattice-cavity` (finds the build through `BRITTLE_BUILD`). Plots and "
              "`summary.json` are in `docs/results/lattice_cavity/`; the run folders (traction, regions, fronts, damage.dat of "
              "each ensemble), the plot data and the gnuplot script are not committed: the script regenerates them in "
              "`out/studies/lattice_cavity/`.\n\n")
    md.append(f"Set-up: `scenes/cavity_book.toml` (101 × 117 particles, α_l = 0.01, β_l = 0.6, Born–Mayer B = 5, ε_cr = 0.1 %, "
              f"δt = 0.001, cavity nucleated by removing the central particle, kinematic rim unless stated). Rates ≥ 0.04 C_L: {S['0.135']['n']} realizations, "
              f"run until the longitudinal wave reaches the lattice edge (Δa ≈ {f(S['0.135']['da_end'],2)} l_c at 0.135 C_L). "
              f"Rates 0.022–0.007 C_L: {S['0.022']['n']} realizations, absorbing layer of 10 l_c, Δa = {f(S['0.022']['da_end'],2)} l_c. "
              f"0.00135 C_L: {S['0.00135']['n']} realizations, absorbing layer, Δa = {f(S['0.00135']['da_end'],2)} l_c "
              f"({round(S['0.00135']['da_end']/(0.00135*CL*0.001))} steps per realization). The low-rate Δa were chosen from a measured cost of about 0.28 ms per step and realization on an unloaded core "
              f"(11817 particles) to fit about 45 CPU-minutes; on the shared machine the four low-rate ensembles took {sum(S[r]['wall'] for r in lo)/60:.0f} min "
              f"of wall time with {S['0.00135']['threads']} threads. "
              "The script takes other values through its environment variables (LATTICE_*_DELTA_A, LATTICE_*_REALIZATIONS).\n\n")
    md.append("## Radial traction at the rim (Fig. 3.37)\n\n![high rates](lattice_cavity/traction_high.png)\n\n![low rates](lattice_cavity/traction_low.png)\n\n")
    md.append("| ȧ/C_L | peak σ_r^c/K0 | (3.6) ρC_Lȧ/K0 | peak/(3.6) | saturation σ_r^c/K0 | saturation/peak | saturation/(3.6) | std at end | realizations |\n|---|---|---|---|---|---|---|---|---|\n")
    for r in rates:
        s = S[r]
        md.append(f"| {r} | {f(s['peak'],4)} (Δa = {f(s['peak_da'],2)}) | {f(s['front'],4)} | {f(s['peak']/s['front'],2)} | {f(s['sat'],4)} | {f(s['ratio'],2)} | {f(s['sat']/s['front'],2)} | {f(s['std_end'],4)} | {s['n']} |\n")
    md.append(f"\nSaturation = mean over the last 40 % of the run. Saturation/peak at ȧ ≥ 0.04 C_L: {', '.join(f(S[r]['ratio'],2) for r in hi)} "
              "(book: 0.32–0.36).\n\n")
    md.append("Mean traction σ_r^c/K0 (ensemble mean) in windows of Δa/l_c — whether the low-rate curves rise, fall or level off "
              f"(static value (3.8) = {STATIC} K0):\n\n| ȧ/C_L | " + " | ".join(S['0.022']['windows'].keys()) + " |\n|---|" + "---|"*len(S['0.022']['windows']) + "\n")
    for r in lo: md.append(f"| {r} | " + " | ".join(f(v, 4) for v in S[r]['windows'].values()) + " |\n")
    md.append("\n## Damage per region (Fig. 3.36) and energies (Fig. 3.33)\n\n![damage](lattice_cavity/damage_regions.png)\n\n"
              "![energies 0.135](lattice_cavity/energies_0.135.png)\n\n![energies 0.00135](lattice_cavity/energies_0.00135.png)\n\n"
              "K, P, D as defined in §3.4, summed over the five regions A–E (the region set covers the rim to the inscribed radius; "
              "at 0.00135 C_L the outer radius is the inner edge of the absorbing layer).\n\n")
    md.append("## Damage patterns (Fig. 3.31)\n\n![patterns](lattice_cavity/damage_patterns.png)\n\n"
              "The book's fourth pattern (0.000135 C_L) needs 10× the 0.00135 run; 0.04 C_L is shown instead.\n\n")
    md.append("## Front velocities\n\nFronts from the fraction of broken links in 1 l_c rings around the rim (fronts.csv of each realization): comminuted "
              "front = outer edge of the rings next to the rim with n/N ≥ c (c = `cavity.comminuted_fraction`, 1/2 here); damage front = outermost ring with n/N ≥ 2 % "
              f"(at low rates: the tips of the radial macrocracks). Velocity = least-squares slope while the front is more than {FRONT_GAP:g} l_c "
              f"beyond the rim and less than {R_FRONT:g} l_c from the centre (before the lattice edge or the absorbing layer); mean ± std over the "
              "realizations (in brackets: how many had enough points, where fewer than 10); nan: too few points.\n\n"
              "| ȧ/C_L | comminuted front / C_L | damage front / C_L | fronts from |\n|---|---|---|---|\n")
    for r in rates: md.append(f"| {r} | {ms(S[r]['v_comm'])} | {ms(S[r]['v_dam'])} | {S[r]['fronts_from']} |\n")
    md.append("\nBook: comminuted 0.25–0.3 C_L and damaged 0.8–0.9 C_L at 0.135 C_L; macrocracks 0.25–0.35 C_L at low rates.\n\n")
    if study:
        md.append("## Rim law: kinematic against wall (candidate cause 1)\n\n"
                  "`cavity.rim = \"wall\"` (docs/equations/lattice.md L18): a rigid frictionless cylinder that only pushes (penalty k_w = 100 k̄, "
                  "critical normal dashpot), against the default kinematic rim (particles carried on their rays at ȧ). Same lattices (seed 1, "
                  f"realizations 0–{W['0.135']['n']-1}), same set-up, run until the wave reaches the edge.\n\n![rim laws](lattice_cavity/traction_rim_laws.png)\n\n"
                  "| ȧ/C_L | rim | peak/(3.6) | peak at Δa/l_c | peak after Δa = 0.1 l_c /(3.6) | saturation σ_r^c/K0 | saturation/peak | saturation/(3.6) | comminuted front / C_L | damage front / C_L |\n|---|---|---|---|---|---|---|---|---|---|\n")
        for r in hi:
            for lab, s in [("kinematic", S[r]), ("wall", W[r])]:
                md.append(f"| {r} | {lab} | {f(s['peak']/s['front'],2)} | {f(s['peak_da'],2)} | {f(s['peak_late']/s['front'],2)} | {f(s['sat'],4)} | {f(s['ratio'],2)} | {f(s['sat']/s['front'],2)} | {ms(s['v_comm'])} | {ms(s['v_dam'])} |\n")
        md.append("\nBook: saturation/peak 0.32–0.36; at 0.135 C_L comminuted front 0.25–0.3 C_L, damage front 0.8–0.9 C_L.\n\n")
        md.append("## Comminution threshold (cavity.comminuted_fraction)\n\nComminuted-front velocity / C_L at 0.135 C_L for n/N ≥ c in the rings next to the "
                  "rim (the dynamics are the same for every c; only the observation changes), mean ± std over 10 realizations:\n\n"
                  "| c | kinematic rim | wall rim |\n|---|---|---|\n")
        for c in ["0.5", "0.75", "0.9"]:
            md.append(f"| {c} | {ms(T[('kinematic', c)]['v_comm'])} | {ms(T[('wall', c)]['v_comm'])} |\n")
        md.append("\nBook: 0.25–0.3 C_L (it says only that n/N → 1 in the comminuted region).\n\n")
    open(os.path.join(os.path.dirname(docs), "lattice_cavity.md"), "w").write("".join(md))
    print("wrote", os.path.join(os.path.dirname(docs), "lattice_cavity.md"))


COMMANDS = {"write_page": write_page}


def main(argv):
    """Runs COMMANDS[argv[1]] with argv[1:] (its argv[0] is the command name)."""
    if len(argv) < 2 or argv[1] not in COMMANDS:
        sys.exit(f"usage: python3 -m studies.lattice_cavity {{{'|'.join(COMMANDS)}}} ARGS...")
    return COMMANDS[argv[1]](argv[1:])


if __name__ == "__main__":
    main(sys.argv)
